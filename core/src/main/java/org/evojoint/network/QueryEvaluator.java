package org.evojoint.network;

/**
 * Evaluates a network for one input at a time without allocating: the path for correcting single
 * orientations. Not thread-safe; one per thread.
 *
 * <p>Each node sums its bias and its incoming contributions in the same order as {@link BatchKernel} and
 * applies the same activation code, so a query gives bit-for-bit the batch kernel's output.
 */
public final class QueryEvaluator {

    private final int inputs, outputs, nodes;
    private final int[] inStart, from;
    private final double[] weight, bias, gain;
    private final int[] kind;
    private final double[] value;

    QueryEvaluator(Topology t, double[] params) {
        inputs = t.inputCount();
        outputs = t.outputCount();
        nodes = t.nodeCount();
        int links = t.linkCount();
        inStart = new int[nodes + 1];
        for (int j = 0; j <= nodes; j++) {
            inStart[j] = j == nodes ? links : t.inStart(j);
        }
        from = new int[links];
        weight = new double[links];
        for (int l = 0; l < links; l++) {
            from[l] = t.from(l);
            weight[l] = params[l];
        }
        bias = new double[nodes];
        gain = new double[nodes];
        kind = new int[nodes];
        for (int j = 0; j < nodes; j++) {
            gain[j] = t.gain(j);
            if (j >= inputs) {
                bias[j] = params[t.biasIndex(j)];
                kind[j] = t.activation(j).ordinal();
            }
        }
        value = new double[nodes];
    }

    /** Evaluates the network at {@code in[inOff ..]} and writes the outputs to {@code out[outOff ..]}. */
    public void evaluate(double[] in, int inOff, double[] out, int outOff) {
        double[] v = value;
        for (int c = 0; c < inputs; c++) {
            v[c] = in[inOff + c];
        }
        for (int j = inputs; j < nodes; j++) {
            double s = bias[j];
            for (int l = inStart[j], end = inStart[j + 1]; l < end; l++) {
                s = Math.fma(weight[l], v[from[l]], s);
            }
            int k = kind[j];
            double x = gain[j] * s;
            if (k == 0) {
                v[j] = 1 / (1 + Activation.exp(-Math.min(Activation.LOGISTIC_CLAMP, x)));
            } else if (k == 1) {
                v[j] = 1 - 2 / (1 + Activation.exp(2 * Math.max(-Activation.TANH_CLAMP, x)));
            } else {
                v[j] = gain[j] == 1 ? s : x;
            }
        }
        for (int k = 0; k < outputs; k++) {
            out[outOff + k] = v[nodes - outputs + k];
        }
    }
}
