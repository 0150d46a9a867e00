package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A table of the report, independent of how it is written: an id (its file name stem), a title, column names and
 * rows of cells. Numbers keep their full value: the CSV form writes them exactly ({@link Double#toString}), the
 * Markdown form rounds them for reading. Immutable.
 *
 * @param id      the file name stem ({@code table3}, {@code cells}): letters, digits and '-'
 * @param title   a one-line title
 * @param note    what the table shows, where its values come from (Markdown, may be empty)
 * @param columns the column names
 * @param rows    the rows, each with one cell per column
 */
public record Table(String id, String title, String note, List<String> columns, List<List<Cell>> rows) {

    public Table {
        Figure.checkId(id);
        columns = List.copyOf(columns);
        List<List<Cell>> copy = new ArrayList<>(rows.size());
        for (List<Cell> r : rows) {
            if (r.size() != columns.size()) {
                throw new IllegalArgumentException("table " + id + ": a row has " + r.size() + " cells for "
                        + columns.size() + " columns");
            }
            copy.add(List.copyOf(r));
        }
        rows = List.copyOf(copy);
    }

    /** One cell: a text, or a number shown with {@code digits} significant digits in Markdown. */
    public sealed interface Cell permits Text, Number {
        /** The cell as CSV writes it (unquoted). */
        String csv();

        /** The cell as Markdown shows it. */
        String markdown();
    }

    /** A text cell. */
    public record Text(String text) implements Cell {
        @Override
        public String csv() {
            return text;
        }

        @Override
        public String markdown() {
            return text.replace("|", "\\|");
        }
    }

    /**
     * A number; NaN shows as an empty cell. In Markdown rounded to {@code digits} significant digits, trailing zeros
     * dropped, in plain notation between 0.001 and 100,000 and in scientific notation ({@code 2.43e-4}) outside;
     * integers as integers.
     */
    public record Number(double value, int digits) implements Cell {
        @Override
        public String csv() {
            return Double.isNaN(value) ? "" : value == Math.rint(value) && Math.abs(value) < 1e15
                    ? Long.toString((long) value) : Double.toString(value);
        }

        @Override
        public String markdown() {
            return format(value, digits);
        }
    }

    public static Cell text(String s) {
        return new Text(s);
    }

    public static Cell number(double v) {
        return new Number(v, 3);
    }

    public static Cell number(double v, int digits) {
        return new Number(v, digits);
    }

    /** {@code mean ± sd} as one text cell, both rounded to {@code digits} significant digits. */
    public static Cell meanSd(Stats s, int digits) {
        return new Text(format(s.mean(), digits) + " ± " + format(s.sd(), digits));
    }

    /** {@code value} rounded for reading (see {@link Number}); NaN as an empty text. */
    public static String format(double value, int digits) {
        if (Double.isNaN(value)) {
            return "";
        }
        if (value == Math.rint(value) && Math.abs(value) < 1e6) {
            return Long.toString((long) value);
        }
        double a = Math.abs(value);
        if (a != 0 && (a < 1e-3 || a >= 1e5)) {
            String s = String.format(Locale.ROOT, "%." + (digits - 1) + "e", value);
            int e = s.indexOf('e');
            String mantissa = s.substring(0, e), exp = s.substring(e + 1);
            if (mantissa.contains(".")) {
                mantissa = mantissa.replaceAll("\\.?0+$", "");
            }
            return mantissa + "e" + Integer.parseInt(exp);
        }
        java.math.BigDecimal d = new java.math.BigDecimal(value).round(new java.math.MathContext(digits,
                java.math.RoundingMode.HALF_EVEN));
        return d.stripTrailingZeros().toPlainString();
    }

    /** The table as RFC 4180 CSV: a header row, then the rows; a field with a comma, quote or line break quoted. */
    public String toCsv() {
        StringBuilder sb = new StringBuilder();
        line(sb, columns);
        for (List<Cell> r : rows) {
            line(sb, r.stream().map(Cell::csv).toList());
        }
        return sb.toString();
    }

    /** The table as a GitHub-flavoured Markdown table (no title). */
    public String toMarkdown() {
        StringBuilder sb = new StringBuilder("|");
        columns.forEach(c -> sb.append(' ').append(c.replace("|", "\\|")).append(" |"));
        sb.append("\n|");
        columns.forEach(c -> sb.append("---|"));
        sb.append('\n');
        for (List<Cell> r : rows) {
            sb.append('|');
            r.forEach(c -> sb.append(' ').append(c.markdown()).append(" |"));
            sb.append('\n');
        }
        return sb.toString();
    }

    private static void line(StringBuilder sb, List<String> fields) {
        for (int i = 0; i < fields.size(); i++) {
            sb.append(i == 0 ? "" : ",").append(csvField(fields.get(i)));
        }
        sb.append('\n');
    }

    /** RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled. */
    static String csvField(String s) {
        if (s.indexOf(',') < 0 && s.indexOf('"') < 0 && s.indexOf('\n') < 0 && s.indexOf('\r') < 0) {
            return s;
        }
        return '"' + s.replace("\"", "\"\"") + '"';
    }
}
