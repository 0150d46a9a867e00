package org.evojoint.evolution;

/** Goodness-of-fit helpers for the operator tests. */
final class Statistics {

    private Statistics() {
    }

    /** Pearson's chi-square statistic of observed counts against expected probabilities. */
    static double chiSquare(long[] observed, double[] probability) {
        long n = 0;
        for (long o : observed) {
            n += o;
        }
        double x = 0;
        for (int i = 0; i < observed.length; i++) {
            double e = n * probability[i];
            x += (observed[i] - e) * (observed[i] - e) / e;
        }
        return x;
    }

    /**
     * An upper critical value of the chi-square distribution with {@code df} degrees of freedom at about the
     * 0.001 level, by the Wilson-Hilferty approximation (z = 3.09).
     */
    static double critical(int df) {
        double z = 3.09, a = 2.0 / (9 * df);
        double c = 1 - a + z * Math.sqrt(a);
        return df * c * c * c;
    }
}
