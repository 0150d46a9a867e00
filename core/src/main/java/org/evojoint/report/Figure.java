package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * A plot of the report, independent of any plotting toolkit: what is on each axis (an x axis may name its integer
 * positions, for categories such as a family's joints), the series of points (each point with an optional error
 * bar and label), an optional second y axis, vertical markers and horizontal levels. A renderer draws it;
 * {@link #toCsv()} is its data, one row per point. Immutable.
 *
 * @param id      the file name stem ({@code fig3}): letters, digits and '-'
 * @param title   a one-line title
 * @param caption what is plotted, the PCA convention, what the error bars are, what is the paper's and what is
 *                evojoint's (Markdown)
 * @param x       the x axis
 * @param y       the (left) y axis
 * @param y2      the right y axis, or null for none
 * @param series  the series, in drawing order
 * @param markers vertical lines at given x values
 * @param levels  horizontal lines at given values of the left y axis (targets, baselines)
 */
public record Figure(String id, String title, String caption, Axis x, Axis y, Axis y2, List<Series> series,
                     List<Marker> markers, List<Level> levels) {

    public Figure {
        checkId(id);
        series = List.copyOf(series);
        markers = List.copyOf(markers);
        levels = List.copyOf(levels);
        if (!y.categories().isEmpty() || (y2 != null && !y2.categories().isEmpty())) {
            throw new IllegalArgumentException("figure " + id + ": only the x axis may have categories");
        }
        for (Series s : series) {
            if (s.secondAxis() && y2 == null) {
                throw new IllegalArgumentException("figure " + id + ": series " + s.name()
                        + " is on a second y axis the figure does not have");
            }
        }
    }

    /** A figure without horizontal levels. */
    public Figure(String id, String title, String caption, Axis x, Axis y, Axis y2, List<Series> series,
                  List<Marker> markers) {
        this(id, title, caption, x, y, y2, series, markers, List.of());
    }

    static void checkId(String id) {
        if (id == null || !id.matches("[A-Za-z0-9][A-Za-z0-9-]*")) {
            throw new IllegalArgumentException("a report file id must be letters, digits and '-', got " + id);
        }
    }

    /**
     * An axis: its label, whether it is logarithmic, and for a categorical axis the names of its integer positions
     * 0, 1, ... (empty for a numeric axis); a categorical axis is linear, and its ticks are the names.
     */
    public record Axis(String label, boolean log, List<String> categories) {
        public Axis {
            categories = List.copyOf(categories);
            if (log && !categories.isEmpty()) {
                throw new IllegalArgumentException("axis " + label + ": a categorical axis cannot be logarithmic");
            }
        }

        /** A numeric axis. */
        public Axis(String label, boolean log) {
            this(label, log, List.of());
        }

        public static Axis linear(String label) {
            return new Axis(label, false);
        }

        public static Axis log(String label) {
            return new Axis(label, true);
        }

        /** An axis whose positions 0, 1, ... are named {@code categories}, in order. */
        public static Axis categorical(String label, List<String> categories) {
            if (categories.isEmpty()) {
                throw new IllegalArgumentException("axis " + label + ": a categorical axis needs a category");
            }
            return new Axis(label, false, categories);
        }
    }

    /** How a series is drawn. */
    public enum Style {
        /** Points joined by lines, in the given order. */
        LINE,
        /** Points alone. */
        SCATTER
    }

    /**
     * A series: a name for the legend, which y axis it uses, how it is drawn, its points, and whether it holds
     * reference values (the paper's) rather than evojoint's. The report's figures have no reference series today:
     * the paper's figures are images whose data its text does not give; its tables' values are in the tables.
     *
     * @param name       the legend entry
     * @param secondAxis whether it is plotted against the right y axis
     * @param style      lines or points
     * @param points     the points
     * @param reference  whether the values are the paper's, which a renderer draws apart (grey, dotted)
     */
    public record Series(String name, boolean secondAxis, Style style, List<Point> points, boolean reference) {
        public Series {
            points = List.copyOf(points);
        }

        /** A series of evojoint's values. */
        public Series(String name, boolean secondAxis, Style style, List<Point> points) {
            this(name, secondAxis, style, points, false);
        }

        /** Whether any point has an error bar. */
        public boolean hasErrors() {
            return points.stream().anyMatch(p -> !Double.isNaN(p.yError()));
        }
    }

    /**
     * A point: {@code yError} is the half-length of its error bar (NaN for none), {@code label} text drawn beside
     * it (empty for none).
     */
    public record Point(double x, double y, double yError, String label) {
        public Point {
            label = label == null ? "" : label;
        }

        public static Point of(double x, double y) {
            return new Point(x, y, Double.NaN, "");
        }
    }

    /** A vertical line at {@code x}, labelled. */
    public record Marker(double x, String label) {
    }

    /** A horizontal line at {@code y} on the left y axis, labelled: a target or a baseline. */
    public record Level(double y, String label) {
    }

    /** The number of series drawn on either axis. */
    public int seriesCount() {
        return series.size();
    }

    /**
     * The plotted data as CSV: {@code series,axis,x,y,y_error,label}, one row per point in series order, numbers
     * written exactly; {@code axis} is {@code y} or {@code y2}. Markers follow as rows of series {@code marker}
     * ({@code marker,x,X,,,label}), then levels ({@code marker,y,,Y,,label}), then a categorical x axis's names
     * ({@code category,x,X,,,name}, X the position). A reference series' name is written as {@code paper: NAME}.
     */
    public String toCsv() {
        StringBuilder sb = new StringBuilder("series,axis,x,y,y_error,label\n");
        for (Series s : series) {
            for (Point p : s.points()) {
                sb.append(Table.csvField(s.reference() ? "paper: " + s.name() : s.name())).append(',').append(s.secondAxis() ? "y2" : "y").append(',')
                        .append(num(p.x())).append(',').append(num(p.y())).append(',').append(num(p.yError()))
                        .append(',').append(Table.csvField(p.label())).append('\n');
            }
        }
        for (Marker m : markers) {
            sb.append("marker,x,").append(num(m.x())).append(",,,").append(Table.csvField(m.label())).append('\n');
        }
        for (Level l : levels) {
            sb.append("marker,y,,").append(num(l.y())).append(",,").append(Table.csvField(l.label())).append('\n');
        }
        for (int i = 0; i < x.categories().size(); i++) {
            sb.append("category,x,").append(num(i)).append(",,,").append(Table.csvField(x.categories().get(i)))
                    .append('\n');
        }
        return sb.toString();
    }

    private static String num(double v) {
        return Double.isNaN(v) ? "" : Double.toString(v);
    }

    /** A builder of series, for the report's figure makers. */
    static final class SeriesBuilder {
        private final String name;
        private final boolean second;
        private final Style style;
        private final List<Point> points = new ArrayList<>();

        SeriesBuilder(String name, boolean second, Style style) {
            this.name = name;
            this.second = second;
            this.style = style;
        }

        SeriesBuilder add(double x, Stats y, String label) {
            points.add(new Point(x, y.mean(), y.n() > 1 ? y.sd() : Double.NaN, label));
            return this;
        }

        SeriesBuilder add(Point p) {
            points.add(p);
            return this;
        }

        Series build() {
            return new Series(name, second, style, points);
        }
    }

    /** {@code 20°}: a radius as point labels show it. */
    static String degrees(double v) {
        return (v == Math.rint(v) ? Long.toString((long) v) : String.format(Locale.ROOT, "%.1f", v)) + "°";
    }
}
