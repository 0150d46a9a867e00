package org.evojoint.training;

import org.evojoint.network.Topology;
import org.evojoint.random.Rng;

/** Initial weights and biases. */
public final class WeightInit {

    public static final String UNIFORM = "uniform";
    public static final String FAN_IN = "fan-in";

    private WeightInit() {
    }

    /**
     * A parameter vector for {@code t}: {@code uniform} draws every weight and bias from
     * {@code [-range, range]}; {@code fan-in} draws node {@code j}'s incoming weights and bias from
     * {@code [-r, r]} with {@code r = range / sqrt(fan-in + 1)}. Parameters are drawn in parameter-vector order.
     */
    public static double[] initialize(Topology t, String type, double range, Rng rng) {
        double[] p = new double[t.parameterCount()];
        boolean fanIn = FAN_IN.equals(type);
        for (int l = 0; l < t.linkCount(); l++) {
            double r = fanIn ? range / Math.sqrt(fanIn(t, t.to(l)) + 1.0) : range;
            p[l] = rng.nextDouble(-r, r);
        }
        for (int j = t.inputCount(); j < t.nodeCount(); j++) {
            double r = fanIn ? range / Math.sqrt(fanIn(t, j) + 1.0) : range;
            p[t.biasIndex(j)] = rng.nextDouble(-r, r);
        }
        return p;
    }

    private static int fanIn(Topology t, int node) {
        return t.inStart(node + 1) - t.inStart(node);
    }
}
