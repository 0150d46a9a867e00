package org.evojoint.metrics;

/**
 * The network as a validity classifier; "positive" means invalid (the network corrects the orientation).
 *
 * @param truePositive  invalid patterns the network corrects
 * @param falsePositive valid patterns the network corrects
 * @param trueNegative  valid patterns the network leaves alone
 * @param falseNegative invalid patterns the network leaves alone
 */
public record Confusion(long truePositive, long falsePositive, long trueNegative, long falseNegative) {

    public long total() {
        return truePositive + falsePositive + trueNegative + falseNegative;
    }

    /** The share of patterns classified correctly, or NaN when there are none. */
    public double accuracy() {
        long t = total();
        return t == 0 ? Double.NaN : (truePositive + trueNegative) / (double) t;
    }
}
