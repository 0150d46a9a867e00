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
 * @param thresholdDeg      the turn above which the network counts as correcting (classifying invalid)
 * @param confusion         the validity confusion counts at that threshold
 */
public record ErrorReport(int patterns, double sse, double mse, double meanPythagorean, double maxPythagorean,
                          double meanAngularDeg, double maxAngularDeg, double thresholdDeg, Confusion confusion) {
}
