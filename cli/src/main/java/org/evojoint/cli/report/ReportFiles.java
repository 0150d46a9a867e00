package org.evojoint.cli.report;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import javax.imageio.ImageIO;

import org.evojoint.io.AtomicFiles;
import org.evojoint.io.OutputPathException;
import org.evojoint.report.Figure;
import org.evojoint.report.Report;
import org.evojoint.report.Table;
import org.jfree.chart.JFreeChart;
import org.jfree.svg.SVGGraphics2D;

/**
 * The files of a {@link Report}: every table as {@code ID.csv} and its section of {@code index.md} as {@code ID.md},
 * every figure as {@code ID.png} and/or {@code ID.svg} with its data as {@code ID.csv} and its section as
 * {@code ID.md}, and {@code index.md}. Everything is
 * rendered in memory first, so that a failure leaves nothing written; then each file is written atomically.
 *
 * <p>Charts are drawn by JFreeChart, headless: PNG through {@link ImageIO}, SVG through JFreeSVG's
 * {@link SVGGraphics2D} (a Graphics2D that writes SVG elements, so the SVG is the same drawing as the PNG, text
 * as text). JFreeSVG names its clip paths with a prefix that defaults to the clock; it is set to the figure's id
 * here, which makes the SVG deterministic.
 */
public final class ReportFiles {

    /** The image formats a report can be drawn in. */
    public static final List<String> FORMATS = List.of("png", "svg");
    /** Every chart's size in pixels. */
    public static final int WIDTH = 960, HEIGHT = 600;
    public static final String INDEX = "index.md";

    private ReportFiles() {
    }

    /** The report's files by name, in writing order ({@code index.md} last). {@code formats}: of {@link #FORMATS}. */
    public static Map<String, byte[]> render(Report report, List<String> formats) {
        Map<String, byte[]> files = new LinkedHashMap<>();
        for (Table t : report.tables()) {
            files.put(t.id() + ".csv", utf8(t.toCsv()));
            files.put(t.id() + ".md", utf8(Report.section(t)));
        }
        for (Figure f : report.figures()) {
            files.put(f.id() + ".csv", utf8(f.toCsv()));
            JFreeChart chart = Charts.chart(f);
            for (String fmt : formats) {
                files.put(f.id() + "." + fmt, fmt.equals("png") ? png(chart) : svg(chart, f.id()));
            }
            files.put(f.id() + ".md", utf8(Report.section(f, formats)));
        }
        files.put(INDEX, utf8(report.index(formats)));
        return files;
    }

    /**
     * The names of the files a report writes: its tables, its figures' images and data, and the index. An earlier
     * report's file of such a name that this report does not write (a Fig. 5 of a combination no longer chosen)
     * is removed, so that the directory holds one report; every other file is left alone.
     */
    static final Pattern OWN = Pattern.compile("(cells|table2|table3|amb|family|valid-poses|steep"
            + "|(ablation|comparison)(-joints)?)\\.(csv|md)"
            + "|fig(3|4|9|10|11|5-[0-9]+|-family|-(ablation|comparison)(-paired)?)\\.(png|svg|csv|md)|index\\.md");

    /**
     * Writes {@code files} into the directory {@code out} (created if missing), each atomically, replacing files
     * of the same names, then removes the files of an earlier report that this one does not have ({@link #OWN});
     * other files are left alone.
     *
     * @throws OutputPathException when {@code out} is not a directory or cannot be created or written
     */
    public static void write(Map<String, byte[]> files, Path out) {
        checkDirectory(out);
        try {
            Files.createDirectories(out);
        } catch (IOException e) {
            throw new OutputPathException(out, "cannot be created: " + reason(e));
        }
        for (Map.Entry<String, byte[]> f : files.entrySet()) {
            try {
                AtomicFiles.write(out.resolve(f.getKey()), o -> o.write(f.getValue()));
            } catch (UncheckedIOException e) {
                throw new OutputPathException(out, "cannot be written: " + reason(e.getCause()));
            }
        }
        try (Stream<Path> list = Files.list(out)) {
            for (Path p : (Iterable<Path>) list::iterator) {
                String name = p.getFileName().toString();
                if (!files.containsKey(name) && OWN.matcher(name).matches() && Files.isRegularFile(p)) {
                    Files.delete(p);
                }
            }
        } catch (IOException e) {
            throw new OutputPathException(out, "cannot remove an earlier report's file: " + reason(e));
        }
    }

    /** Refuses an {@code out} that exists and is no directory, or lies below a file. */
    public static void checkDirectory(Path out) {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new OutputPathException(out, "is a file, not a directory; give a directory for the report");
        }
        AtomicFiles.checkCreatable(out, out);
    }

    private static String reason(Throwable e) {
        if (e instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof java.nio.file.FileSystemException fs && fs.getReason() != null) {
            return fs.getReason();
        }
        return e == null ? "unknown reason" : String.valueOf(e.getMessage());
    }

    static byte[] png(JFreeChart chart) {
        BufferedImage image = chart.createBufferedImage(WIDTH, HEIGHT);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(image, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // a memory stream does not fail
        }
        return out.toByteArray();
    }

    static byte[] svg(JFreeChart chart, String id) {
        SVGGraphics2D g = new SVGGraphics2D(WIDTH, HEIGHT);
        g.setDefsKeyPrefix(id + "-");
        // coordinates to a hundredth of a pixel, not to 16 digits: a third of the size, the same picture
        g.setGeomDoubleConverter(ReportFiles::hundredths);
        chart.draw(g, Charts.area(WIDTH, HEIGHT));
        return utf8(g.getSVGDocument());
    }

    /** {@code v} rounded to two decimals, written as Java writes doubles ({@code 707.0}, {@code 481.75}). */
    static String hundredths(double v) {
        return Double.toString(Math.round(v * 100) / 100.0);
    }

    private static byte[] utf8(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }
}
