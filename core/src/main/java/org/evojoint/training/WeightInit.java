package org.evojoint.training;

import java.util.List;

import org.evojoint.io.Labeled;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;

/** How initial weights and biases are drawn. */
public enum WeightInit implements Labeled {
    /** Every weight and bias uniform in {@code [-range, range]}. */
    UNIFORM("uniform"),
    /** Node {@code j}'s incoming weights and bias uniform in {@code [-r, r]}, {@code r = range / sqrt(fan-in + 1)}. */
    FAN_IN("fan-in");

    private final String label;

    WeightInit(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static WeightInit fromLabel(String label) {
        return Labeled.fromLabel(WeightInit.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }

    /** A parameter vector for {@code t} drawn this way; parameters are drawn in parameter-vector order. */
    public double[] initialize(Topology t, double range, Rng rng) {
        double[] p = new double[t.parameterCount()];
        boolean fanIn = this == FAN_IN;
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

    /** {@code type.initialize(t, range, rng)}. */
    public static double[] initialize(Topology t, WeightInit type, double range, Rng rng) {
        return type.initialize(t, range, rng);
    }

    private static int fanIn(Topology t, int node) {
        return t.inStart(node + 1) - t.inStart(node);
    }
}
