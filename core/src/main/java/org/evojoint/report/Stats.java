package org.evojoint.report;

/**
 * The spread of one figure over the repeats of a combination: count, mean, sample standard deviation (divisor
 * {@code n - 1}; 0 for a single value, which has no spread to show), minimum and maximum. Immutable.
 *
 * @param n    number of values
 * @param mean their mean
 * @param sd   their sample standard deviation
 * @param min  the smallest
 * @param max  the largest
 */
public record Stats(int n, double mean, double sd, double min, double max) {

    public Stats {
        if (n < 1) {
            throw new IllegalArgumentException("statistics need at least one value, got " + n);
        }
    }

    /** The statistics of {@code values} (at least one), summed in the given order. */
    public static Stats of(double... values) {
        int n = values.length;
        if (n == 0) {
            throw new IllegalArgumentException("statistics need at least one value");
        }
        double sum = 0, min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        for (double v : values) {
            sum += v;
            min = Math.min(min, v);
            max = Math.max(max, v);
        }
        double mean = sum / n;
        double ss = 0;
        for (double v : values) {
            ss += (v - mean) * (v - mean);
        }
        return new Stats(n, mean, n == 1 ? 0 : Math.sqrt(ss / (n - 1)), min, max);
    }

    /** The statistics of one figure of every element of {@code items}. */
    public static <T> Stats of(java.util.List<T> items, java.util.function.ToDoubleFunction<T> figure) {
        return of(items.stream().mapToDouble(figure).toArray());
    }
}
