package org.evojoint.network;

/**
 * A deliberately naive evaluator, independent of {@link BatchKernel} and {@link QueryEvaluator}: one pattern at
 * a time, every node's net input found by scanning all links, and the textbook activations with
 * {@link Math#exp} and {@link Math#tanh}. Only the documented parameter layout (weights in link order, then the
 * biases of the non-input nodes in node order) is shared with the code under test.
 */
final class ReferenceEvaluator {

    private ReferenceEvaluator() {
    }

    /** The outputs for one input vector. */
    static double[] evaluate(Topology t, double[] params, double[] input) {
        int n = t.nodeCount(), in = t.inputCount(), links = t.linkCount();
        double[] v = new double[n];
        System.arraycopy(input, 0, v, 0, in);
        for (int j = in; j < n; j++) {
            double s = params[links + (j - in)];
            for (int l = 0; l < links; l++) {
                if (t.to(l) == j) {
                    s += params[l] * v[t.from(l)];
                }
            }
            double x = t.gain(j) * s;
            switch (t.activation(j)) {
                case LOGISTIC:
                    v[j] = 1 / (1 + Math.exp(-x));
                    break;
                case TANH:
                    v[j] = Math.tanh(x);
                    break;
                default:
                    v[j] = x;
            }
        }
        double[] out = new double[t.outputCount()];
        System.arraycopy(v, n - out.length, out, 0, out.length);
        return out;
    }

    /** Outputs for all patterns, {@code [output][pattern]}. */
    static double[][] forward(Topology t, double[] params, double[][] in, int patterns) {
        double[][] out = new double[t.outputCount()][patterns];
        double[] x = new double[t.inputCount()];
        for (int p = 0; p < patterns; p++) {
            for (int c = 0; c < x.length; c++) {
                x[c] = in[c][p];
            }
            double[] y = evaluate(t, params, x);
            for (int k = 0; k < y.length; k++) {
                out[k][p] = y[k];
            }
        }
        return out;
    }
}
