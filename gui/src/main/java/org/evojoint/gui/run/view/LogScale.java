package org.evojoint.gui.run.view;

import javafx.scene.chart.NumberAxis;
import javafx.util.StringConverter;

/**
 * A log scale on a {@link NumberAxis} (JavaFX has no log axis): the chart is given log10 of each value, and the axis
 * spans whole decades with one tick per decade (or per few decades, for wide ranges), labelled 10ᵏ.
 */
final class LogScale {

    /** Values at or below zero (an exact fit) are drawn at this floor. */
    static final double FLOOR = 1e-12;
    private static final int MAX_TICKS = 8;

    private final NumberAxis axis;

    LogScale(NumberAxis axis) {
        this.axis = axis;
        axis.setAutoRanging(false);
        axis.setMinorTickVisible(false);
        axis.setTickLabelFormatter(new StringConverter<>() {
            @Override
            public String toString(Number n) {
                double v = n.doubleValue();
                return Math.abs(v - Math.rint(v)) < 1e-9 ? NumberText.decade((int) Math.rint(v)) : "";
            }

            @Override
            public Number fromString(String s) {
                return NumberText.decadeExponent(s); // the axis coordinate is the exponent
            }
        });
        fit(Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY);
    }

    /** The plotted coordinate of {@code value}. */
    static double of(double value) {
        return Math.log10(Math.max(value, FLOOR));
    }

    /**
     * Spans the whole decades around plotted coordinates from {@code min} to {@code max}; one decade below 1 when
     * {@code min > max} (nothing plotted).
     */
    void fit(double min, double max) {
        if (min > max) {
            min = -1;
            max = 0;
        }
        double lower = Math.floor(min);
        double upper = Math.max(Math.ceil(max), lower + 1);
        axis.setLowerBound(lower);
        axis.setUpperBound(upper);
        axis.setTickUnit(Math.max(1, Math.ceil((upper - lower) / MAX_TICKS)));
    }
}
