package org.evojoint.cli.report;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Paint;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import java.util.List;
import java.util.Locale;

import org.evojoint.report.Figure;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.axis.SymbolAxis;
import org.jfree.chart.axis.TickUnits;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.labels.XYItemLabelGenerator;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.text.TextUtils;
import org.jfree.chart.ui.RectangleAnchor;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * Turns a report {@link Figure} into a JFreeChart chart: an XY plot, the x axis and one or two y axes (linear or
 * logarithmic; a categorical x axis as JFreeChart's {@code SymbolAxis}, its positions named), each axis's series in
 * one dataset drawn by an error-bar renderer (lines and points, or points only), point labels, vertical markers
 * and horizontal levels. A reference series (the paper's values) is drawn grey and dotted with
 * open points, and its legend entry starts with "paper: ". Colours come from one fixed palette in series order, so that the same
 * figure always draws the same picture, and a series keeps its colour whichever axis it is on.
 *
 * <p>On a logarithmic axis an error bar whose lower end would reach zero or below (a standard deviation larger than
 * the mean) is drawn down to a tenth of the mean; the data CSV keeps the true deviation.
 */
final class Charts {

    /** Tableau's ten colours: distinct in print and for the common colour-vision deficiencies. */
    private static final Color[] PALETTE = {new Color(0x4E79A7), new Color(0xF28E2B), new Color(0xE15759),
        new Color(0x76B7B2), new Color(0x59A14F), new Color(0xEDC948), new Color(0xB07AA1), new Color(0xFF9DA7),
        new Color(0x9C755F), new Color(0xBAB0AC)};
    /** The paper's values: grey, dotted, open points, so that they never pass for evojoint's. */
    private static final Color REFERENCE = new Color(0x555555);
    private static final Font FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 12);

    static {
        // rotated text (the y axes' labels) as text, not as glyph outlines: readable and searchable in the SVG
        TextUtils.setUseDrawRotatedStringWorkaround(false);
    }

    private Charts() {
    }

    static JFreeChart chart(Figure f) {
        XYPlot plot = new XYPlot();
        plot.setDomainAxis(axis(f.x()));
        plot.setRangeAxis(0, axis(f.y()));
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(new Color(0xDDDDDD));
        plot.setRangeGridlinePaint(new Color(0xDDDDDD));
        add(plot, 0, f, false);
        if (f.y2() != null) {
            plot.setRangeAxis(1, axis(f.y2()));
            add(plot, 1, f, true);
        }
        for (int i = 0; i < plot.getRangeAxisCount(); i++) {
            widenFlat(plot, plot.getRangeAxis(i));
        }
        if (f.x().categories().isEmpty()) {
            widenFlat(plot, plot.getDomainAxis());
        }
        for (Figure.Marker m : f.markers()) {
            ValueMarker vm = marker(m.x(), m.label());
            vm.setLabelAnchor(RectangleAnchor.TOP_RIGHT);
            vm.setLabelTextAnchor(TextAnchor.TOP_LEFT);
            plot.addDomainMarker(vm);
        }
        List<Figure.Level> levels = new java.util.ArrayList<>(f.levels());
        levels.sort(java.util.Comparator.comparingDouble(l -> -l.y()));
        for (int i = 0; i < levels.size(); i++) {
            Figure.Level l = levels.get(i);
            ValueMarker vm = marker(l.y(), l.label());
            // labels above their lines, from the highest down at the right and the left end in turn, so that
            // two close levels do not write over each other
            vm.setLabelAnchor(i % 2 == 0 ? RectangleAnchor.TOP_RIGHT : RectangleAnchor.TOP_LEFT);
            vm.setLabelTextAnchor(i % 2 == 0 ? TextAnchor.BOTTOM_RIGHT : TextAnchor.BOTTOM_LEFT);
            vm.setLabelBackgroundColor(new Color(255, 255, 255, 200));
            plot.addRangeMarker(vm);
        }
        includeLevels(plot, f);
        JFreeChart chart = new JFreeChart(f.title(), new Font(Font.SANS_SERIF, Font.BOLD, 14), plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        chart.getLegend().setItemFont(FONT);
        chart.setAntiAlias(true);
        chart.setTextAntiAlias(true);
        return chart;
    }

    /**
     * Gives a linear axis whose data are all one value (Fig. 10's angles below 90 degrees, all 0) a range of its
     * own: JFreeChart would auto-range it to 1e-8 about the value and label every tick "0" or "-0".
     */
    private static void widenFlat(XYPlot plot, ValueAxis axis) {
        if (!(axis instanceof NumberAxis)) {
            return;
        }
        org.jfree.data.Range r = plot.getDataRange(axis);
        if (r != null && r.getLength() == 0) {
            double v = r.getCentralValue(), d = v == 0 ? 1 : Math.abs(v) * 0.1;
            axis.setRange(v - d, v + d);
        }
    }

    /**
     * Widens the left axis to show every level: JFreeChart ranges an axis over its data alone, so a target far
     * below the points (a family's errors ten times the target's) would not be drawn.
     */
    private static void includeLevels(XYPlot plot, Figure f) {
        ValueAxis axis = plot.getRangeAxis(0);
        if (f.levels().isEmpty() || !(axis instanceof NumberAxis)) {
            return;
        }
        org.jfree.data.Range r = axis.getRange();
        double lo = r.getLowerBound(), hi = r.getUpperBound();
        for (Figure.Level l : f.levels()) {
            lo = Math.min(lo, l.y());
            hi = Math.max(hi, l.y());
        }
        if (lo < r.getLowerBound() || hi > r.getUpperBound()) {
            double margin = (hi - lo) * 0.05;
            // no negative range below levels and data that are all positive (errors)
            double low = lo < r.getLowerBound() ? lo >= 0 ? Math.max(0, lo - margin) : lo - margin : lo;
            axis.setRange(low, hi > r.getUpperBound() ? hi + margin : hi);
        }
    }

    /** A dashed dark-grey line at {@code value}, labelled: a vertical marker or a horizontal level. */
    private static ValueMarker marker(double value, String label) {
        ValueMarker vm = new ValueMarker(value, Color.DARK_GRAY, new BasicStroke(1.2f, BasicStroke.CAP_BUTT,
                BasicStroke.JOIN_MITER, 10, new float[] {6, 4}, 0));
        vm.setLabel(label);
        vm.setLabelFont(FONT);
        return vm;
    }

    private static ValueAxis axis(Figure.Axis a) {
        ValueAxis axis;
        if (!a.categories().isEmpty()) {
            // integer positions named by the categories, every one shown; long names turned upright so that
            // a family's 25 joint names fit side by side
            SymbolAxis c = new SymbolAxis(a.label(), a.categories().toArray(new String[0]));
            c.setGridBandsVisible(false);
            int chars = a.categories().stream().mapToInt(String::length).sum();
            c.setVerticalTickLabels(chars > 60);
            c.setTickLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
            axis = c;
        } else if (a.log()) {
            LogAxis log = new LogAxis(a.label());
            log.setSmallestValue(1e-12);
            // ticks as 2.51E-4 rather than powers with fractional exponents; Locale.ROOT, whatever the machine's
            log.setNumberFormatOverride(new DecimalFormat("0.00E0", DecimalFormatSymbols.getInstance(Locale.ROOT)));
            // tick steps of at least a tenth of a decade: finer ones crowd the axis with near-equal labels
            TickUnits steps = new TickUnits();
            for (double step : new double[] {0.1, 0.2, 0.25, 0.5, 1, 2, 3, 5, 10}) {
                steps.add(new NumberTickUnit(step));
            }
            log.setStandardTickUnits(steps);
            axis = log;
        } else {
            NumberAxis n = new NumberAxis(a.label());
            n.setAutoRangeIncludesZero(false);
            n.setAutoRangeStickyZero(false); // a margin below a zero minimum too, so that points at 0 are not cut in half
            n.setStandardTickUnits(decimalTickUnits());
            axis = n;
        }
        axis.setLabelFont(FONT);
        return axis;
    }

    /**
     * Tick steps of 1, 2, 2.5 and 5 times a power of ten, each labelled with the decimals it needs, so that
     * neighbouring ticks never read the same. (JFreeChart's standard units label a step of 0.0005 with three
     * decimals: 0.0335 and 0.034 both read "0.034".)
     */
    static TickUnits decimalTickUnits() {
        TickUnits units = new TickUnits();
        DecimalFormatSymbols root = DecimalFormatSymbols.getInstance(Locale.ROOT);
        for (int e = -12; e <= 12; e++) {
            for (double m : new double[] {1, 2, 2.5, 5}) {
                int decimals = Math.max(0, -e + (m == 2.5 ? 1 : 0));
                DecimalFormat f = new DecimalFormat(decimals == 0 ? "0" : "0." + "0".repeat(decimals), root);
                units.add(new NumberTickUnit(m * Math.pow(10, e), f));
            }
        }
        return units;
    }

    /** The series of {@code f} on axis {@code index} ({@code second}: the right axis) as one dataset and renderer. */
    private static void add(XYPlot plot, int index, Figure f, boolean second) {
        YIntervalSeriesCollection data = new YIntervalSeriesCollection();
        List<Figure.Series> all = f.series();
        // error bars only where there are any: an error renderer draws a (zero-length) bar and caps for every
        // point, which for Fig. 5's thousand points triples the SVG for nothing
        boolean errors = all.stream().anyMatch(x -> x.secondAxis() == second && x.hasErrors());
        XYLineAndShapeRenderer r;
        if (errors) {
            XYErrorRenderer e = new XYErrorRenderer();
            e.setDrawXError(false);
            e.setCapLength(6);
            r = e;
        } else {
            r = new XYLineAndShapeRenderer();
        }
        boolean log = (second ? f.y2() : f.y()).log();
        int k = 0;
        for (int s = 0; s < all.size(); s++) {
            Figure.Series series = all.get(s);
            if (series.secondAxis() != second) {
                continue;
            }
            // the name is the key; the legend shows it, so the same name on both axes is kept apart by its index
            YIntervalSeries ys = new YIntervalSeries(s + ": " + series.name(), false, true);
            for (Figure.Point p : series.points()) {
                double e = Double.isNaN(p.yError()) ? 0 : p.yError();
                double lo = p.y() - e;
                if (log && lo <= 0) {
                    lo = p.y() / 10;
                }
                ys.add(p.x(), p.y(), lo, p.y() + e);
            }
            data.addSeries(ys);
            Paint colour = series.reference() ? REFERENCE : PALETTE[s % PALETTE.length];
            boolean scatter = series.style() == Figure.Style.SCATTER;
            r.setSeriesPaint(k, colour);
            r.setSeriesLinesVisible(k, !scatter);
            r.setSeriesShapesVisible(k, true);
            r.setSeriesShape(k, shape(scatter ? 2.5 : 3.5));
            float[] dash = series.reference() ? new float[] {1.5f, 3} : second ? new float[] {5, 3} : null;
            r.setSeriesStroke(k, new BasicStroke(second ? 1.5f : 2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND,
                    10, dash, 0));
            r.setSeriesShapesFilled(k, !series.reference());
            boolean labels = series.points().stream().anyMatch(p -> !p.label().isEmpty());
            r.setSeriesItemLabelsVisible(k, labels);
            k++;
        }
        r.setDefaultItemLabelFont(new Font(Font.SANS_SERIF, Font.PLAIN, 10));
        r.setDefaultItemLabelGenerator(labels(f));
        r.setLegendItemLabelGenerator((dataset, series) -> {
            String key = dataset.getSeriesKey(series).toString();
            Figure.Series fs = f.series().get(Integer.parseInt(key.substring(0, key.indexOf(':'))));
            return (fs.reference() ? "paper: " : "") + fs.name();
        });
        plot.setDataset(index, data);
        plot.setRenderer(index, r);
        plot.mapDatasetToRangeAxis(index, index);
    }

    private static Shape shape(double radius) {
        return new Ellipse2D.Double(-radius, -radius, 2 * radius, 2 * radius);
    }

    /** Each point's own label, by the figure's series index that the series key starts with. */
    private static XYItemLabelGenerator labels(Figure f) {
        return (dataset, series, item) -> {
            String key = dataset.getSeriesKey(series).toString();
            int s = Integer.parseInt(key.substring(0, key.indexOf(':')));
            return f.series().get(s).points().get(item).label();
        };
    }

    /** The drawing area, in pixels, of every chart. */
    static Rectangle2D area(int width, int height) {
        return new Rectangle2D.Double(0, 0, width, height);
    }
}
