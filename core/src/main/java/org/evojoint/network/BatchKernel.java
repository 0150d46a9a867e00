package org.evojoint.network;

import org.evojoint.dataset.PatternSet;

/**
 * The batch evaluator: forward passes and full-batch gradients of one topology over a pattern set. One
 * instance per thread (it owns its scratch memory); it allocates nothing per call.
 *
 * <p><b>Layout.</b> Structure-of-arrays, pattern-major: every node has an array of activations for a tile of
 * {@link #TILE} patterns, and each link is one {@code y[p] += w * x[p]} loop over the tile, which HotSpot's C2
 * vectorises. That handles any feed-forward graph (skip links, hidden-to-hidden links) at dense-layer speed.
 * Input and target tiles are copied to offset-0 scratch arrays because C2 does not vectorise loops that mix
 * {@code a[p]} with {@code b[p0 + p]}.
 *
 * <p><b>Gradients.</b> C2 does not vectorise floating-point reductions ({@code s += a[p] * b[p]}), so gradient
 * contributions are accumulated element-wise into one tile-long scratch array per parameter and summed once per
 * call. The loss is {@code E = SSE / 2}; its gradient with respect to every weight and bias is returned.
 *
 * <p>Summation order depends only on the pattern count and {@link #TILE}, so results are reproducible bit for
 * bit, whatever thread runs them.
 */
public final class BatchKernel {

    /** Patterns per tile: large enough for long vector loops, small enough to keep the working set in cache. */
    public static final int TILE = 128;

    private final Topology topology;
    private final int inputs, outputs, nodes, links;
    private final int[] from, inStart;
    private final int[] kind; // 0 logistic, 1 tanh, 2 identity
    private final double[] gain;
    private final double[][] act, delta, acc;
    private final double[][] target;
    private final double[] sseAcc;

    public BatchKernel(Topology t) {
        this.topology = t;
        inputs = t.inputCount();
        outputs = t.outputCount();
        nodes = t.nodeCount();
        links = t.linkCount();
        from = new int[links];
        for (int l = 0; l < links; l++) {
            from[l] = t.from(l);
        }
        inStart = new int[nodes + 1];
        for (int j = 0; j <= nodes; j++) {
            inStart[j] = j == nodes ? links : t.inStart(j);
        }
        kind = new int[nodes];
        gain = new double[nodes];
        for (int j = 0; j < nodes; j++) {
            gain[j] = t.gain(j);
            kind[j] = j < inputs ? -1 : t.activation(j).ordinal();
        }
        act = new double[nodes][TILE];
        delta = new double[nodes][];
        for (int j = inputs; j < nodes; j++) {
            delta[j] = new double[TILE];
        }
        acc = new double[t.parameterCount()][TILE];
        target = new double[outputs][TILE];
        sseAcc = new double[TILE];
    }

    public Topology topology() {
        return topology;
    }

    /**
     * Computes the outputs for all patterns of {@code inputs} ({@code inputs[c][i]}, {@code n} patterns) into
     * {@code out[k][i]}. {@code out} is modified; nothing else is.
     */
    public void forward(double[] params, double[][] in, int n, double[][] out) {
        for (int p0 = 0; p0 < n; p0 += TILE) {
            int m = Math.min(TILE, n - p0);
            forwardTile(params, in, p0, m);
            for (int k = 0; k < outputs; k++) {
                System.arraycopy(act[nodes - outputs + k], 0, out[k], p0, m);
            }
        }
    }

    /** The sum of squared errors of the network on {@code set}. */
    public double sse(double[] params, PatternSet set) {
        double[][] in = set.inputs(), tg = set.targets();
        int n = set.size();
        java.util.Arrays.fill(sseAcc, 0);
        for (int p0 = 0; p0 < n; p0 += TILE) {
            int m = Math.min(TILE, n - p0);
            forwardTile(params, in, p0, m);
            for (int k = 0; k < outputs; k++) {
                double[] y = act[nodes - outputs + k], t = target[k];
                System.arraycopy(tg[k], p0, t, 0, m);
                for (int p = 0; p < m; p++) {
                    double e = y[p] - t[p];
                    sseAcc[p] += e * e;
                }
            }
        }
        return sum(sseAcc, TILE);
    }

    /**
     * Writes the gradient of {@code SSE / 2} over all patterns of {@code set} into {@code grad} (length
     * {@link Topology#parameterCount()}, modified) and returns the SSE at {@code params}.
     */
    public double gradient(double[] params, PatternSet set, double[] grad) {
        double[][] in = set.inputs(), tg = set.targets();
        int n = set.size();
        for (double[] a : acc) {
            java.util.Arrays.fill(a, 0);
        }
        java.util.Arrays.fill(sseAcc, 0);
        for (int p0 = 0; p0 < n; p0 += TILE) {
            int m = Math.min(TILE, n - p0);
            forwardTile(params, in, p0, m);
            for (int k = 0; k < outputs; k++) {
                System.arraycopy(tg[k], p0, target[k], 0, m);
            }
            backwardTile(params, m);
        }
        for (int i = 0; i < grad.length; i++) {
            grad[i] = sum(acc[i], TILE);
        }
        return sum(sseAcc, TILE);
    }

    private void forwardTile(double[] params, double[][] in, int p0, int m) {
        for (int c = 0; c < inputs; c++) {
            System.arraycopy(in[c], p0, act[c], 0, m);
        }
        for (int j = inputs; j < nodes; j++) {
            double[] y = act[j];
            double b = params[links + j - inputs];
            int first = inStart[j], last = inStart[j + 1] - 1;
            int k = kind[j];
            double g = gain[j];
            if (first > last) { // no incoming links: a constant node
                double v = Activation.values()[k].apply(g * b);
                for (int p = 0; p < m; p++) {
                    y[p] = v;
                }
                continue;
            }
            // the bias and the first link in one pass, the last link fused with the activation: the same sums,
            // in the same order, as bias-then-every-link, with two passes over the tile saved
            double w0 = params[first];
            double[] x0 = act[from[first]];
            if (first == last) {
                activate(y, x0, b, w0, m, k, g, true);
                continue;
            }
            for (int p = 0; p < m; p++) {
                y[p] = b + w0 * x0[p];
            }
            for (int l = first + 1; l < last; l++) {
                double w = params[l];
                double[] x = act[from[l]];
                for (int p = 0; p < m; p++) {
                    y[p] += w * x[p];
                }
            }
            activate(y, act[from[last]], 0, params[last], m, k, g, false);
        }
    }

    /**
     * {@code y = f(g s)} with {@code s = y + w x} (or {@code s = b + w x} when {@code fresh}).
     *
     * <p>The clamps are one-sided on purpose: {@link Activation#exp} only misbehaves for large negative
     * arguments (its polynomial changes sign), which the logistic meets for large positive inputs and tanh for
     * large negative ones; on the other side the exponential overflows to infinity and the formula gives the
     * exact limit. One {@code Math.min} costs half of a two-sided clamp in a vectorised loop.
     */
    private static void activate(double[] y, double[] x, double b, double w, int m, int kind, double g, boolean fresh) {
        if (kind == 0) {
            if (fresh) {
                for (int p = 0; p < m; p++) {
                    y[p] = 1 / (1 + Activation.exp(-Math.min(Activation.LOGISTIC_CLAMP, g * (b + w * x[p]))));
                }
            } else {
                for (int p = 0; p < m; p++) {
                    y[p] = 1 / (1 + Activation.exp(-Math.min(Activation.LOGISTIC_CLAMP, g * (y[p] + w * x[p]))));
                }
            }
        } else if (kind == 1) {
            if (fresh) {
                for (int p = 0; p < m; p++) {
                    y[p] = 1 - 2 / (1 + Activation.exp(2 * Math.max(-Activation.TANH_CLAMP, g * (b + w * x[p]))));
                }
            } else {
                for (int p = 0; p < m; p++) {
                    y[p] = 1 - 2 / (1 + Activation.exp(2 * Math.max(-Activation.TANH_CLAMP, g * (y[p] + w * x[p]))));
                }
            }
        } else if (g != 1) {
            if (fresh) {
                for (int p = 0; p < m; p++) {
                    y[p] = g * (b + w * x[p]);
                }
            } else {
                for (int p = 0; p < m; p++) {
                    y[p] = g * (y[p] + w * x[p]);
                }
            }
        } else if (fresh) {
            for (int p = 0; p < m; p++) {
                y[p] = b + w * x[p];
            }
        } else {
            for (int p = 0; p < m; p++) {
                y[p] += w * x[p];
            }
        }
    }

    private void backwardTile(double[] params, int m) {
        for (int k = 0; k < outputs; k++) {
            double[] d = delta[nodes - outputs + k], y = act[nodes - outputs + k], t = target[k];
            for (int p = 0; p < m; p++) {
                double e = y[p] - t[p];
                d[p] = e;
                sseAcc[p] += e * e;
            }
        }
        for (int j = inputs; j < nodes - outputs; j++) {
            java.util.Arrays.fill(delta[j], 0, m, 0);
        }
        for (int j = nodes - 1; j >= inputs; j--) {
            double[] d = delta[j], y = act[j];
            double g = gain[j];
            double[] gb = acc[links + j - inputs];
            // the activation's derivative and the bias gradient in one pass
            if (kind[j] == 0) {
                for (int p = 0; p < m; p++) {
                    double dp = d[p] * (g * (y[p] * (1 - y[p])));
                    d[p] = dp;
                    gb[p] += dp;
                }
            } else if (kind[j] == 1) {
                for (int p = 0; p < m; p++) {
                    double dp = d[p] * (g * (1 - y[p] * y[p]));
                    d[p] = dp;
                    gb[p] += dp;
                }
            } else if (g != 1) {
                for (int p = 0; p < m; p++) {
                    double dp = d[p] * g;
                    d[p] = dp;
                    gb[p] += dp;
                }
            } else {
                for (int p = 0; p < m; p++) {
                    gb[p] += d[p];
                }
            }
            for (int l = inStart[j], end = inStart[j + 1]; l < end; l++) {
                int s = from[l];
                double[] x = act[s], gl = acc[l];
                if (s >= inputs) {
                    double w = params[l];
                    double[] ds = delta[s];
                    for (int p = 0; p < m; p++) {
                        gl[p] += d[p] * x[p];
                        ds[p] += w * d[p];
                    }
                } else {
                    for (int p = 0; p < m; p++) {
                        gl[p] += d[p] * x[p];
                    }
                }
            }
        }
    }

    /** A fixed-order sum with four interleaved partial sums. */
    private static double sum(double[] a, int n) {
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
        int p = 0;
        for (; p + 3 < n; p += 4) {
            s0 += a[p];
            s1 += a[p + 1];
            s2 += a[p + 2];
            s3 += a[p + 3];
        }
        for (; p < n; p++) {
            s0 += a[p];
        }
        return (s0 + s1) + (s2 + s3);
    }
}
