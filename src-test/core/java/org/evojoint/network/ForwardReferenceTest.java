package org.evojoint.network;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.dataset.PatternSet;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The batch kernel computes the network's function (against a naive evaluator with {@code Math.exp}), the
 * single-query evaluator reproduces it bit for bit, and the kernel's SSE is the SSE of its own outputs.
 */
class ForwardReferenceTest {

    @ParameterizedTest(name = "{0} patterns")
    @ValueSource(ints = {1, 127, 128, 129, 300})
    void forwardMatchesTheNaiveReference(int n) {
        for (int trial = 0; trial < 6; trial++) {
            Rng rng = Rng.seeded(100 * n + trial);
            Topology t = Nets.randomTopology(rng, trial * 2, 0.3 + 0.1 * trial, trial % 2 == 1);
            double[] w = Nets.randomParams(t, 1.0, rng);
            PatternSet set = Nets.randomPatterns(n, rng);
            double[][] out = new double[4][n];

            new BatchKernel(t).forward(w, set.inputs(), n, out);

            double[][] ref = ReferenceEvaluator.forward(t, w, set.inputs(), n);
            for (int k = 0; k < 4; k++) {
                for (int p = 0; p < n; p++) {
                    assertThat(out[k][p]).as("%s output %d pattern %d", t, k, p)
                            .isCloseTo(ref[k][p], within(1e-12 * Math.max(1, Math.abs(ref[k][p]))));
                }
            }
        }
    }

    @ParameterizedTest(name = "{0} patterns")
    @ValueSource(ints = {1, 127, 129, 300})
    void queryEvaluatorEqualsTheBatchKernelBitForBit(int n) {
        for (int trial = 0; trial < 6; trial++) {
            Rng rng = Rng.seeded(200 * n + trial);
            Topology t = Nets.randomTopology(rng, trial * 3, 0.5, trial % 2 == 0);
            double[] w = Nets.randomParams(t, 1.5, rng);
            PatternSet set = Nets.randomPatterns(n, rng);
            Network net = Network.of(t, w);
            double[][] out = net.forward(set.inputs(), n);
            QueryEvaluator q = net.newQuery();
            double[] in = new double[4 * n], res = new double[4 * n + 3];
            for (int p = 0; p < n; p++) {
                for (int c = 0; c < 4; c++) {
                    in[4 * p + c] = set.inputs()[c][p];
                }
            }

            for (int p = 0; p < n; p++) {
                q.evaluate(in, 4 * p, res, 4 * p + 3);
            }

            for (int p = 0; p < n; p++) {
                for (int k = 0; k < 4; k++) {
                    assertThat(Double.doubleToRawLongBits(res[4 * p + 3 + k])).as("pattern %d output %d", p, k)
                            .isEqualTo(Double.doubleToRawLongBits(out[k][p]));
                }
            }
        }
    }

    @ParameterizedTest(name = "{0}")
    @ValueSource(strings = {"complete", "layered", "sparse chain"})
    void queryEvaluatorEqualsTheBatchKernelOnGmlpsAndLayeredNets(String kind) {
        // a complete GMLP (every node's sources one run, the last one the node before), a layered net (levels of
        // twenty), and a chain with links dropped (several runs, last links from the node before or not)
        Rng rng = Rng.seeded(kind.hashCode());
        Topology t = switch (kind) {
            case "complete" -> Topology.complete(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
            case "layered" -> Topology.layered(4, 20, 4, Activation.TANH, Activation.IDENTITY);
            default -> Nets.randomTopology(rng, 20, 0.4, false);
        };
        Network net = Network.of(t, Nets.randomParams(t, 2.0, rng));
        int n = 500;
        PatternSet set = Nets.randomPatterns(n, rng);
        double[][] out = net.forward(set.inputs(), n);
        QueryEvaluator q = net.newQuery();
        double[] in = new double[4], res = new double[4];

        for (int p = 0; p < n; p++) {
            for (int c = 0; c < 4; c++) {
                in[c] = set.inputs()[c][p];
            }
            q.evaluate(in, 0, res, 0);
            for (int k = 0; k < 4; k++) {
                assertThat(Double.doubleToRawLongBits(res[k])).as("%s, pattern %d output %d", kind, p, k)
                        .isEqualTo(Double.doubleToRawLongBits(out[k][p]));
            }
        }
    }

    @ParameterizedTest(name = "{0} patterns")
    @ValueSource(ints = {1, 5, 127, 128, 129, 256, 300})
    void sseIsTheSseOfTheForwardOutputs(int n) {
        Rng rng = Rng.seeded(300 + n);
        Topology t = Nets.randomTopology(rng, 5, 0.5, true);
        double[] w = Nets.randomParams(t, 1.0, rng);
        PatternSet set = Nets.randomPatterns(n, rng);
        double[][] out = new double[4][n];
        BatchKernel k = new BatchKernel(t);
        k.forward(w, set.inputs(), n, out);

        double sse = k.sse(w, set);

        // bit for bit in the kernel's documented summation order: per tile slot across tiles (fused), then 8
        // interleaved partial sums
        double[] slot = new double[BatchKernel.TILE];
        for (int p0 = 0; p0 < n; p0 += BatchKernel.TILE) {
            for (int c = 0; c < 4; c++) {
                for (int p = p0; p < Math.min(n, p0 + BatchKernel.TILE); p++) {
                    double e = out[c][p] - set.targets()[c][p];
                    slot[p - p0] = Math.fma(e, e, slot[p - p0]);
                }
            }
        }
        double[] part = new double[8];
        for (int p = 0; p < slot.length; p++) {
            part[p % 8] += slot[p];
        }
        double ordered = ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
        assertThat(Double.doubleToRawLongBits(sse)).isEqualTo(Double.doubleToRawLongBits(ordered));
        // and to rounding in any order
        double plain = 0;
        for (int c = 0; c < 4; c++) {
            for (int p = 0; p < n; p++) {
                double e = out[c][p] - set.targets()[c][p];
                plain += e * e;
            }
        }
        assertThat(sse).isCloseTo(plain, within(1e-13 * plain));
    }

    @ParameterizedTest(name = "seed {0}")
    @ValueSource(longs = {1, 2, 3})
    void foldedGainsGiveTheSameFunction(long seed) {
        Rng rng = Rng.seeded(seed);
        Topology t = Nets.randomTopology(rng, 6, 0.5, true);
        double[] w = Nets.randomParams(t, 1.0, rng);
        PatternSet set = Nets.randomPatterns(50, rng);
        Network net = Network.of(t, w);

        Network folded = net.foldGains();

        assertThat(folded.topology().hasGains()).isFalse();
        double[][] a = net.forward(set.inputs(), 50), b = folded.forward(set.inputs(), 50);
        for (int k = 0; k < 4; k++) {
            for (int p = 0; p < 50; p++) {
                assertThat(b[k][p]).isCloseTo(a[k][p], within(1e-12 * Math.max(1, Math.abs(a[k][p]))));
            }
        }
    }
}
