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
 * bounded below by the sum of its nodes' latencies: the last link's multiply-add, the activation's exponential
 * and its division. Those nodes take {@link Activation#logisticShortChain} and {@link Activation#tanhShortChain},
 * which compute the same values with fewer operations one after another, and a node whose last link comes from
 * the node just computed takes that value from a register rather than from the array it was stored to. Every
 * sum reads its sources in runs of consecutive slots (a GMLP node's sources are one or a few runs), so that the
 * many links of a GMLP cost as few instructions as possible beside the chain.
 */
public final class QueryEvaluator {

    private final int inputs, outputs;
    /** Per evaluation slot (inputs first, then level by level): the first of its incoming links' weights. */
    private final int[] inStart;
    /**
     * Per slot, its incoming links as runs of consecutive source slots (a GMLP's node has one or a few):
     * runs {@code [sourceRunStart[s], sourceRunStart[s + 1])}, each from slot {@code runSource[r]} on for
     * {@code runLength[r]} links. The sums then read sources at affine indices, which HotSpot checks once per run
     * instead of loading an index and checking it per link.
     */
    private final int[] sourceRunStart, runSource, runLength;
    private final double[] weight, bias, gain;
    /** Per run of slots: whether it is one node whose last link comes from the run before, itself one node. */
    private final boolean[] chainedToPrevious;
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
        int[] from = new int[links];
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
        sourceRunStart = new int[n + 1];
        int[] src = new int[links], len = new int[links];
        int runs = 0;
        for (int s = 0; s < n; s++) {
            sourceRunStart[s] = runs;
            for (int l = inStart[s]; l < inStart[s + 1]; l++) {
                if (l > inStart[s] && from[l] == from[l - 1] + 1) {
                    len[runs - 1]++;
                } else {
                    src[runs] = from[l];
                    len[runs++] = 1;
                }
            }
        }
        sourceRunStart[n] = runs;
        runSource = Arrays.copyOf(src, runs);
        runLength = Arrays.copyOf(len, runs);
        int[] rs = new int[n], re = new int[n], rk = new int[n];
        boolean[] ru = new boolean[n];
        runs = 0;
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
        chainedToPrevious = new boolean[runs];
        for (int r = 1; r < runs; r++) {
            int s = rs[r];
            chainedToPrevious[r] = re[r] - s == 1 && re[r - 1] - rs[r - 1] == 1 && inStart[s + 1] > inStart[s]
                    && from[inStart[s + 1] - 1] == rs[r - 1];
        }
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
        double previous = 0; // the value of the run before when that run is one node: kept out of memory
        for (int r = 0; r < runStart.length; r++) {
            int s0 = runStart[r], s1 = runEnd[r];
            if (s1 - s0 == 1) { // a level of one node, as in a GMLP's chain: what counts is its latency
                double a;
                if (chainedToPrevious[r]) {
                    // the last link's source is the value just computed: taken from the register, not reloaded
                    // from the array it was stored to (a store-to-load forwarding less on the chain), same value
                    int last = inStart[s0 + 1] - 1;
                    a = Math.fma(weight[last], previous, sum(v, s0, sourceRunStart[s0 + 1] - 1, runLength[
                            sourceRunStart[s0 + 1] - 1] - 1));
                } else {
                    a = sum(v, s0, sourceRunStart[s0 + 1], 0);
                }
                previous = activateOne(a, s0, runKind[r], runUnitGain[r]);
                v[s0] = previous;
            } else {
                for (int s = s0; s < s1; s++) {
                    v[s] = sum(v, s, sourceRunStart[s + 1], 0);
                }
                activate(v, s0, s1, runKind[r], runUnitGain[r]);
            }
        }
        for (int k = 0; k < outputs; k++) {
            out[outOff + k] = v[outputSlot[k]];
        }
    }

    /**
     * Slot {@code s}'s bias plus its links, in the batch kernel's order, up to (not including) run
     * {@code runEnd}, whose first {@code partial} links are then added too.
     */
    private double sum(double[] v, int s, int runEnd, int partial) {
        double a = bias[s];
        int l = inStart[s];
        for (int r = sourceRunStart[s]; r < runEnd; r++) {
            int from = runSource[r];
            for (int i = 0, n = runLength[r]; i < n; i++) {
                a = Math.fma(weight[l + i], v[from + i], a);
            }
            l += runLength[r];
        }
        if (partial > 0) {
            int from = runSource[runEnd];
            for (int i = 0; i < partial; i++) {
                a = Math.fma(weight[l + i], v[from + i], a);
            }
        }
        return a;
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
