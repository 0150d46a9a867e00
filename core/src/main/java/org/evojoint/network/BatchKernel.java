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
    private final int[] outStart, outTarget, outLink; // per node: outgoing links, targets descending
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
        outStart = new int[nodes + 1];
        outTarget = new int[links];
        outLink = new int[links];
        for (int l = 0; l < links; l++) {
            outStart[from[l] + 1]++;
        }
        for (int j = 0; j < nodes; j++) {
            outStart[j + 1] += outStart[j];
        }
        int[] fill = outStart.clone();
        for (int l = links - 1; l >= 0; l--) { // links are sorted by target: backwards gives targets descending
            int s = from[l];
            outTarget[fill[s]] = t.to(l);
            outLink[fill[s]++] = l;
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
                    sseAcc[p] = Math.fma(e, e, sseAcc[p]);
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
        java.util.Arrays.fill(sseAcc, 0); // the accumulators were cleared after the previous call's reduction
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
            java.util.Arrays.fill(acc[i], 0); // while it is in the first-level cache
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
            // links in blocks of four: y = fma(w3, x3, fma(w2, x2, fma(w1, x1, fma(w0, x0, y)))) is the same
            // sequence of operations as one link at a time, with one load and store of y per block instead of four;
            // the first block starts from the bias itself, which saves filling y with it
            int l = inStart[j], end = inStart[j + 1];
            if (end - l >= 4) {
                links4FromBias(y, act[from[l]], act[from[l + 1]], act[from[l + 2]], act[from[l + 3]], params[l],
                        params[l + 1], params[l + 2], params[l + 3], b, m);
                l += 4;
            } else {
                for (int p = 0; p < m; p++) {
                    y[p] = b;
                }
            }
            for (; l + 3 < end; l += 4) {
                links4(y, act[from[l]], act[from[l + 1]], act[from[l + 2]], act[from[l + 3]], params[l],
                        params[l + 1], params[l + 2], params[l + 3], m);
            }
            for (; l < end; l++) {
                double w = params[l];
                double[] x = act[from[l]];
                for (int p = 0; p < m; p++) {
                    y[p] = Math.fma(w, x[p], y[p]);
                }
            }
            activate(y, m, kind[j], gain[j]);
        }
    }

    private static void links4FromBias(double[] y, double[] a, double[] b, double[] c, double[] d,
                                double wa, double wb, double wc, double wd, double bias, int m) {
        for (int p = 0; p < m; p++) {
            y[p] = Math.fma(wd, d[p], Math.fma(wc, c[p], Math.fma(wb, b[p], Math.fma(wa, a[p], bias))));
        }
    }

    private static void links4(double[] y, double[] a, double[] b, double[] c, double[] d,
                               double wa, double wb, double wc, double wd, int m) {
        for (int p = 0; p < m; p++) {
            y[p] = Math.fma(wd, d[p], Math.fma(wc, c[p], Math.fma(wb, b[p], Math.fma(wa, a[p], y[p]))));
        }
    }

    /**
     * {@code y = f(g y)}, one vectorised loop per node. The activations' clamps are one-sided on purpose:
     * {@link Activation#exp} only misbehaves for large negative arguments (its polynomial changes sign), which the
     * logistic meets for large positive inputs and tanh for large negative ones; on the other side the exponential
     * grows until it overflows to infinity and the formula tends to its limit. One {@code Math.min} costs half of a
     * two-sided clamp in a vectorised loop.
     */
    private static void activate(double[] y, int m, int kind, double g) {
        if (kind == 0) {
            for (int p = 0; p < m; p++) {
                y[p] = Activation.logistic(g * y[p]);
            }
        } else if (kind == 1) {
            for (int p = 0; p < m; p++) {
                y[p] = Activation.tanh(g * y[p]);
            }
        } else if (g != 1) {
            for (int p = 0; p < m; p++) {
                y[p] = g * y[p];
            }
        }
    }

    /**
     * Back-propagation over one tile. Deltas are pulled, not pushed: node {@code j}'s delta sums
     * {@code w_jk delta_k} over its outgoing links with {@code k} descending, which is exactly the order in which
     * pushing from each {@code k} (processed last to first) would have added them, with one store of
     * {@code delta_j} instead of one read-modify-write per link.
     */
    private void backwardTile(double[] params, int m) {
        // output errors first, outputs in order, so that the SSE adds up exactly as in sse()
        for (int k = 0; k < outputs; k++) {
            double[] d = delta[nodes - outputs + k], y = act[nodes - outputs + k], t = target[k];
            for (int p = 0; p < m; p++) {
                double e = y[p] - t[p];
                d[p] = e;
                sseAcc[p] = Math.fma(e, e, sseAcc[p]);
            }
        }
        for (int j = nodes - 1; j >= inputs; j--) {
            double[] d = delta[j], y = act[j];
            int o = outStart[j], end = outStart[j + 1];
            if (j < nodes - outputs) { // a hidden delta starts from +0.0: the first block needs no fill or load
                if (end - o >= 4) {
                    pull4FromZero(d, delta[outTarget[o]], delta[outTarget[o + 1]], delta[outTarget[o + 2]],
                            delta[outTarget[o + 3]], params[outLink[o]], params[outLink[o + 1]],
                            params[outLink[o + 2]], params[outLink[o + 3]], m);
                    o += 4;
                } else {
                    java.util.Arrays.fill(d, 0, m, 0);
                }
            }
            for (; o + 3 < end; o += 4) {
                pull4(d, delta[outTarget[o]], delta[outTarget[o + 1]], delta[outTarget[o + 2]], delta[outTarget[o + 3]],
                        params[outLink[o]], params[outLink[o + 1]], params[outLink[o + 2]], params[outLink[o + 3]], m);
            }
            for (; o < end; o++) {
                double w = params[outLink[o]];
                double[] dk = delta[outTarget[o]];
                for (int p = 0; p < m; p++) {
                    d[p] = Math.fma(w, dk[p], d[p]);
                }
            }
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
            int l = inStart[j], last = inStart[j + 1];
            for (; l + 1 < last; l += 2) {
                grad2(acc[l], acc[l + 1], d, act[from[l]], act[from[l + 1]], m);
            }
            if (l < last) {
                double[] x = act[from[l]], gl = acc[l];
                for (int p = 0; p < m; p++) {
                    gl[p] = Math.fma(d[p], x[p], gl[p]);
                }
            }
        }
    }

    private static void pull4FromZero(double[] d, double[] a, double[] b, double[] c, double[] e,
                               double wa, double wb, double wc, double we, int m) {
        for (int p = 0; p < m; p++) {
            d[p] = Math.fma(we, e[p], Math.fma(wc, c[p], Math.fma(wb, b[p], Math.fma(wa, a[p], 0.0))));
        }
    }

    private static void pull4(double[] d, double[] a, double[] b, double[] c, double[] e,
                              double wa, double wb, double wc, double we, int m) {
        for (int p = 0; p < m; p++) {
            d[p] = Math.fma(we, e[p], Math.fma(wc, c[p], Math.fma(wb, b[p], Math.fma(wa, a[p], d[p]))));
        }
    }

    private static void grad2(double[] g0, double[] g1, double[] d, double[] x0, double[] x1, int m) {
        for (int p = 0; p < m; p++) {
            double dp = d[p];
            g0[p] = Math.fma(dp, x0[p], g0[p]);
            g1[p] = Math.fma(dp, x1[p], g1[p]);
        }
    }

    /** A fixed-order sum with eight interleaved partial sums (enough to hide the latency of an addition). */
    private static double sum(double[] a, int n) {
        double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
        int p = 0;
        for (; p + 7 < n; p += 8) {
            s0 += a[p];
            s1 += a[p + 1];
            s2 += a[p + 2];
            s3 += a[p + 3];
            s4 += a[p + 4];
            s5 += a[p + 5];
            s6 += a[p + 6];
            s7 += a[p + 7];
        }
        for (; p < n; p++) {
            s0 += a[p];
        }
        return ((s0 + s1) + (s2 + s3)) + ((s4 + s5) + (s6 + s7));
    }
}
