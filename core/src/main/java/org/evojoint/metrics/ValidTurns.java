package org.evojoint.metrics;

import org.evojoint.dataset.PatternSet;

/**
 * How far a network's correction turns the valid orientations of a pattern set, which a constraint should leave
 * alone: the distribution of the turns in degrees ({@link Metrics#turn}, after any dead zone) over the valid
 * patterns. Percentiles as {@link DeadZone#percentile} computes them; all NaN (and the share NaN) without valid
 * patterns. Immutable.
 *
 * @param count      valid patterns
 * @param medianDeg  the median turn
 * @param p90Deg     the 90th percentile
 * @param p99Deg     the 99th percentile
 * @param maxDeg     the largest turn
 * @param shareBelow the share of valid patterns turned by less than {@link #SMALL_DEG}
 */
public record ValidTurns(int count, double medianDeg, double p90Deg, double p99Deg, double maxDeg,
                         double shareBelow) {

    /** A turn below which a valid pose counts as left alone (issue 9's target: 99 % of them). */
    public static final double SMALL_DEG = 0.25;

    /** The distribution over the valid patterns of {@code data}, whose turns in radians are {@code turnsRad}. */
    public static ValidTurns of(PatternSet data, double[] turnsRad) {
        int n = 0;
        for (int i = 0; i < data.size(); i++) {
            n += data.valid(i) ? 1 : 0;
        }
        double[] deg = new double[n];
        int k = 0, below = 0;
        double max = n == 0 ? Double.NaN : 0;
        for (int i = 0; i < data.size(); i++) {
            if (data.valid(i)) {
                deg[k] = Math.toDegrees(turnsRad[i]);
                below += deg[k] < SMALL_DEG ? 1 : 0;
                max = Math.max(max, deg[k]);
                k++;
            }
        }
        return new ValidTurns(n, DeadZone.percentile(deg, 50), DeadZone.percentile(deg, 90),
                DeadZone.percentile(deg, 99), max, n == 0 ? Double.NaN : below / (double) n);
    }
}
