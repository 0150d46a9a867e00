package org.evojoint.report;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.stream.Stream;

/**
 * A sweep's report, independent of how it is written: a title, an introduction, its tables and its figures.
 * {@link #index} is the Markdown page that shows every table and links every figure. Immutable.
 *
 * @param title         the page title
 * @param introduction  Markdown paragraphs: the sweep, how many cells are complete, what is whose
 * @param completeCells the cells reported on
 * @param totalCells    the cells of the sweep
 * @param tables        the tables, in page order
 * @param figures       the figures, in page order
 */
public record Report(String title, String introduction, int completeCells, int totalCells, List<Table> tables,
                     List<Figure> figures) {

    public Report {
        tables = List.copyOf(tables);
        figures = List.copyOf(figures);
        // a table and a figure write ID.csv and ID.md alike: one id each, or one would overwrite the other
        Set<String> ids = new HashSet<>();
        for (String id : Stream.concat(tables.stream().map(Table::id), figures.stream().map(Figure::id)).toList()) {
            if (!ids.add(id)) {
                throw new IllegalArgumentException("report: two tables or figures have the id " + id);
            }
        }
    }

    /**
     * {@code index.md}: every table in Markdown with a link to its CSV file, every figure shown (as the first of
     * {@code imageFormats}, which names at least one of {@code png}, {@code svg}) with its caption and links to
     * its image files and its data CSV.
     */
    public String index(List<String> imageFormats) {
        if (imageFormats.isEmpty()) {
            throw new IllegalArgumentException("the index needs an image format to show figures in");
        }
        StringBuilder sb = new StringBuilder("# ").append(title).append("\n\n").append(introduction.strip())
                .append("\n\n");
        if (!tables.isEmpty()) {
            sb.append("## Tables\n\n");
            tables.forEach(t -> sb.append(section(t)).append('\n'));
        }
        if (!figures.isEmpty()) {
            sb.append("## Figures\n\n");
            figures.forEach(f -> sb.append(section(f, imageFormats)).append('\n'));
        }
        return sb.toString().stripTrailing() + "\n";
    }

    /**
     * A table's section of {@link #index}, on its own (written as {@code ID.md}, so that a document can include
     * one table): its title as a level-3 heading, its note, the table in Markdown and a link to its CSV file.
     */
    public static String section(Table t) {
        StringBuilder sb = new StringBuilder("### ").append(t.title()).append("\n\n");
        if (!t.note().isBlank()) {
            sb.append(t.note().strip()).append("\n\n");
        }
        return sb.append(t.toMarkdown()).append('\n').append("Data: [").append(t.id()).append(".csv](")
                .append(t.id()).append(".csv)\n").toString();
    }

    /**
     * A figure's section of {@link #index}, on its own (written as {@code ID.md}): its title, the image in the first
     * of {@code imageFormats}, its caption and links to its image files and data.
     */
    public static String section(Figure f, List<String> imageFormats) {
        StringBuilder sb = new StringBuilder("### ").append(f.title()).append("\n\n");
        sb.append("![").append(f.title().replace("]", "\\]")).append("](").append(f.id()).append('.')
                .append(imageFormats.get(0)).append(")\n\n");
        sb.append(f.caption().strip()).append("\n\nFiles:");
        for (String fmt : imageFormats) {
            sb.append(" [").append(fmt.toUpperCase(java.util.Locale.ROOT)).append("](").append(f.id())
                    .append('.').append(fmt).append(")");
        }
        return sb.append(" [data (CSV)](").append(f.id()).append(".csv)\n").toString();
    }
}
