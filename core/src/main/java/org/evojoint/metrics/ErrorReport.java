package org.evojoint.metrics;

/**
 * The metrics of a network (or any predictor) on one pattern set; see {@link Metrics} for the definitions.
 *
 * @param patterns          number of patterns
 * @param sse               sum over patterns and the 4 outputs of {@code (output - target)^2}
 * @param mse               {@code sse / (patterns * 4)}
 * @param meanPythagorean   mean endpoint distance between ideal and network-corrected limbs (limb length 1)
 * @param maxPythagorean    its maximum
 * @param meanAngularDeg    mean geodesic angle in degrees between ideal and network-corrected orientations
 * @param maxAngularDeg     its maximum
 * @param meanPythagoreanRaw mean endpoint distance with the output applied unnormalised (its length scales the
 *                          limb by {@code |output|^2}; for target {@code endpoint} the output's {@code (x, y, z)}
 *                          is the endpoint)
 * @param maxPythagoreanRaw its maximum
 * @param meanDistance4d    mean 4-D distance {@code min(|o - t|, |o + t|)} between the unit output {@code o} and
 *                          the target {@code t} (the paper's Fig. 5); for target {@code endpoint} the plain
 *                          {@code |(0, b^) - (0, b)|}, a direction having no second quaternion
 * @param maxDistance4d     its maximum
 * @param meanDistance4dRaw the same for the output as it is
 * @param maxDistance4dRaw  its maximum
 * @param thresholdDeg      the turn above which the network counts as correcting (classifying invalid)
 * @param confusion         the validity confusion counts at that threshold
 */
public record ErrorReport(int patterns, double sse, double mse, double meanPythagorean, double maxPythagorean,
                          double meanAngularDeg, double maxAngularDeg, double meanPythagoreanRaw,
                          double maxPythagoreanRaw, double meanDistance4d, double maxDistance4d,
                          double meanDistance4dRaw, double maxDistance4dRaw, double thresholdDeg,
                          Confusion confusion) {
}
