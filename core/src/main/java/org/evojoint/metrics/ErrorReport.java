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
 * @param meanDistance4d    mean 4-D distance {@code min(|k - c|, |k + c|)} between the network's correction
 *                          {@code k} and the exact correction {@code c} (the paper's Fig. 5), equally the distance
 *                          between the network-corrected and the ideal orientations: for target {@code correction}
 *                          the unit output and its target, for {@code corrected} the unit output and its target
 *                          (corrected orientations), for {@code endpoint} {@code between(u, b^)} and
 *                          {@code between(u, b)}
 * @param maxDistance4d     its maximum
 * @param meanDistance4dRaw the same with the output as it is: for target {@code endpoint} the network's correction
 *                          scaled by the length of the output's {@code (x, y, z)}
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
