package org.evojoint.network;

import java.util.Arrays;

/**
 * Evaluates a network for one input at a time without allocating: the path for correcting single
 * orientations. Not thread-safe; one per thread.
 *
 * <p>Nodes are evaluated level by level (a node's level is one more than its deepest source's; the inputs are
 * level 0), and within a level grouped by activation function. All sums of a level are formed first, then its
 * activations are applied in one loop over consecutive slots, which HotSpot vectorises: the independent
 * exponentials of a layer run side by side instead of one after another. The order changes nothing about any
 * node's arithmetic: each sums its bias and its incoming contributions in the same order as {@link BatchKernel},
 * with the same fused multiply-adds and the same activation values, so a query gives bit for bit the batch
 * kernel's output.
 *
 * <p>A network whose hidden nodes form one long chain (a GMLP's) has levels of one node, and its query time is
 * bounded below by the sum of its nodes' latencies: the last link's multiply-add, the activation's exponential and
 * its division. Those nodes take {@link Activation#logisticShortChain} and {@link Activation#tanhShortChain},
 * which compute the same values with fewer operations one after another.
 */
public final class QueryEvaluator {

    private final int inputs, outputs;
    /** Per evaluation slot (inputs first, then level by level): incoming links as slot references. */
    private final int[] inStart, from;
    private final double[] weight, bias, gain;
    /** Runs of slots sharing a level and an activation: [start, end) and the kind (0 logistic, 1 tanh, 2 identity). */
    private final int[] runStart, runEnd, runKind;
    private final boolean[] runUnitGain;
    private final int[] outputSlot;
    private final double[] value;

    QueryEvaluator(Topology t, double[] params) {
        inputs = t.inputCount();
        outputs = t.outputCount();
        int n = t.nodeCount();
        int[] level = new int[n];
        for (int j = inputs; j < n; j++) {
            int d = 0;
            for (int l = t.inStart(j); l < t.inStart(j + 1); l++) {
                d = Math.max(d, level[t.from(l)]);
            }
            level[j] = d + 1;
        }
        Integer[] order = new Integer[n];
        for (int j = 0; j < n; j++) {
            order[j] = j;
        }
        // inputs keep slots 0..inputs-1 (level 0); then by level, by activation, by node
        Arrays.sort(order, (a, b) -> {
            if (level[a] != level[b]) {
                return Integer.compare(level[a], level[b]);
            }
            int ka = a < inputs ? -1 : t.activation(a).ordinal(), kb = b < inputs ? -1 : t.activation(b).ordinal();
            return ka != kb ? Integer.compare(ka, kb) : Integer.compare(a, b);
        });
        int[] slot = new int[n];
        for (int s = 0; s < n; s++) {
            slot[order[s]] = s;
        }
        int links = t.linkCount();
        inStart = new int[n + 1];
        from = new int[links];
        weight = new double[links];
        bias = new double[n];
        gain = new double[n];
        int at = 0;
        for (int s = 0; s < n; s++) {
            int j = order[s];
            inStart[s] = at;
            gain[s] = t.gain(j);
            if (j >= inputs) {
                bias[s] = params[t.biasIndex(j)];
                for (int l = t.inStart(j); l < t.inStart(j + 1); l++) { // the batch kernel's order
                    from[at] = slot[t.from(l)];
                    weight[at++] = params[l];
                }
            }
        }
        inStart[n] = at;
        int[] rs = new int[n], re = new int[n], rk = new int[n];
        boolean[] ru = new boolean[n];
        int runs = 0;
        for (int s = inputs; s < n; ) {
            int j = order[s], k = t.activation(j).ordinal();
            int e = s;
            boolean unit = true;
            while (e < n && level[order[e]] == level[j] && t.activation(order[e]).ordinal() == k) {
                unit &= t.gain(order[e]) == 1;
                e++;
            }
            rs[runs] = s;
            re[runs] = e;
            rk[runs] = k;
            ru[runs++] = unit;
            s = e;
        }
        runStart = Arrays.copyOf(rs, runs);
        runEnd = Arrays.copyOf(re, runs);
        runKind = Arrays.copyOf(rk, runs);
        runUnitGain = Arrays.copyOf(ru, runs);
        outputSlot = new int[outputs];
        for (int k = 0; k < outputs; k++) {
            outputSlot[k] = slot[n - outputs + k];
        }
        value = new double[n];
    }

    /** Evaluates the network at {@code in[inOff ..]} and writes the outputs to {@code out[outOff ..]}. */
    public void evaluate(double[] in, int inOff, double[] out, int outOff) {
        double[] v = value;
        for (int c = 0; c < inputs; c++) {
            v[c] = in[inOff + c];
        }
        for (int r = 0; r < runStart.length; r++) {
            int s0 = runStart[r], s1 = runEnd[r];
            for (int s = s0; s < s1; s++) {
                double a = bias[s];
                for (int l = inStart[s], end = inStart[s + 1]; l < end; l++) {
                    a = Math.fma(weight[l], v[from[l]], a);
                }
                v[s] = a;
            }
            if (s1 - s0 == 1) { // a level of one node, as in a GMLP's chain: what counts is its latency
                v[s0] = activateOne(v[s0], s0, runKind[r], runUnitGain[r]);
            } else {
                activate(v, s0, s1, runKind[r], runUnitGain[r]);
            }
        }
        for (int k = 0; k < outputs; k++) {
            out[outOff + k] = v[outputSlot[k]];
        }
    }

    /** The batch kernel's activation of slot {@code s}'s sum {@code a}, by the shorter dependency chains. */
    private double activateOne(double a, int s, int kind, boolean unitGain) {
        double x = unitGain ? a : gain[s] * a; // times 1 would be exact: skipping it only saves latency
        if (kind == 0) {
            return Activation.logisticShortChain(x);
        }
        return kind == 1 ? Activation.tanhShortChain(x) : x;
    }

    /** The batch kernel's activation arithmetic, on slots {@code [s0, s1)}. */
    private void activate(double[] v, int s0, int s1, int kind, boolean unitGain) {
        double[] g = gain;
        if (kind == 0) {
            for (int s = s0; s < s1; s++) {
                v[s] = Activation.logistic(g[s] * v[s]);
            }
        } else if (kind == 1) {
            for (int s = s0; s < s1; s++) {
                v[s] = Activation.tanh(g[s] * v[s]);
            }
        } else if (!unitGain) {
            for (int s = s0; s < s1; s++) {
                v[s] = g[s] * v[s];
            }
        }
    }
}
