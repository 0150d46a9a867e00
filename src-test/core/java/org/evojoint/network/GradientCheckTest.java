package org.evojoint.network;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import java.util.stream.Stream;

import org.evojoint.dataset.PatternSet;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * {@link BatchKernel#gradient} is the gradient of {@code SSE / 2}: checked against finite differences of
 * {@link BatchKernel#sse} on random GMLPs with every kind of link, all three activations and non-unit gains,
 * for pattern counts on both sides of the tile size. (Encog's wrong hidden delta, issue #243, fails this.)
 */
class GradientCheckTest {

    static Stream<Arguments> cases() {
        return Stream.of(
                Arguments.of(1, 0, 1.0, false, 11L),
                Arguments.of(1, 5, 0.6, true, 12L),
                Arguments.of(127, 3, 0.7, true, 13L),
                Arguments.of(BatchKernel.TILE, 6, 0.5, true, 14L),
                Arguments.of(129, 4, 0.8, false, 15L),
                Arguments.of(129, 8, 0.4, true, 16L),
                Arguments.of(300, 6, 0.6, true, 17L),
                Arguments.of(300, 2, 1.0, true, 18L));
    }

    @ParameterizedTest(name = "[{index}] {0} patterns, {1} hidden, density {2}, gains {3}")
    @MethodSource("cases")
    void gradientMatchesFiniteDifferencesOfHalfTheSse(int patterns, int hidden, double density, boolean gains,
                                                       long seed) {
        Rng rng = Rng.seeded(seed);
        Topology t = Nets.randomTopology(rng, hidden, density, gains);
        double[] w = Nets.randomParams(t, 0.8, rng);
        PatternSet set = Nets.randomPatterns(patterns, rng);
        BatchKernel k = new BatchKernel(t);
        double[] g = new double[t.parameterCount()];
        Arrays.fill(g, Double.NaN);

        k.gradient(w, set, g);

        double gmax = Arrays.stream(g).map(Math::abs).max().orElse(0);
        assertThat(gmax).as("a degenerate case checks nothing").isGreaterThan(1e-3);
        double worst = 0;
        for (int i = 0; i < w.length; i++) {
            double fd = fivePoint(k, w, set, i, 1e-3);
            double scale = Math.max(Math.abs(g[i]), 1e-3 * gmax);
            double rel = Math.abs(fd - g[i]) / scale;
            worst = Math.max(worst, rel);
            assertThat(rel).as("parameter %d of %s: analytic %s, finite differences %s", i, t, g[i], fd)
                    .isLessThan(1e-6);
        }
        assertThat(worst).isLessThan(1e-6);
    }

    @Test
    void everyNodeKindIsExercised() {
        // the parameterized cases draw from all activations and include skip, chain and output-output links
        boolean[] seen = new boolean[Activation.values().length];
        cases().forEach(a -> {
            Object[] x = a.get();
            Topology t = Nets.randomTopology(Rng.seeded((long) x[4]), (int) x[1], (double) x[2], (boolean) x[3]);
            for (int j = t.inputCount(); j < t.nodeCount(); j++) {
                seen[t.activation(j).ordinal()] = true;
            }
            assertThat(t.linkIndex(t.nodeCount() - 2, t.nodeCount() - 1)).isGreaterThanOrEqualTo(0);
            assertThat(t.linkIndex(0, t.nodeCount() - 1)).isGreaterThanOrEqualTo(0);
        });
        assertThat(seen).containsOnly(true);
    }

    @Test
    void gradientReturnsTheSseBitForBitAndOverwritesEveryEntry() {
        Rng rng = Rng.seeded(21);
        Topology t = Nets.randomTopology(rng, 5, 0.6, true);
        double[] w = Nets.randomParams(t, 0.8, rng);
        BatchKernel k = new BatchKernel(t);
        for (int n : new int[] {1, 127, 128, 129, 300}) {
            PatternSet set = Nets.randomPatterns(n, rng);
            double[] g = new double[t.parameterCount()];
            Arrays.fill(g, Double.NaN);

            double sse = k.gradient(w, set, g);

            assertThat(Double.doubleToRawLongBits(sse)).as("%d patterns", n)
                    .isEqualTo(Double.doubleToRawLongBits(k.sse(w, set)));
            assertThat(g).doesNotContain(Double.NaN);
        }
    }

    @Test
    void aReusedKernelCarriesNothingOverFromEarlierCalls() {
        Rng rng = Rng.seeded(22);
        Topology t = Nets.randomTopology(rng, 4, 0.7, true);
        double[] w = Nets.randomParams(t, 0.8, rng);
        PatternSet big = Nets.randomPatterns(300, rng), small = Nets.randomPatterns(3, rng);
        BatchKernel used = new BatchKernel(t);
        double[] g1 = new double[t.parameterCount()], g2 = new double[t.parameterCount()];
        used.gradient(w, big, g1);
        used.sse(w, big);

        double s1 = used.gradient(w, small, g1);
        double s2 = new BatchKernel(t).gradient(w, small, g2);

        assertThat(s1).isEqualTo(s2);
        assertThat(g1).isEqualTo(g2);
        assertThat(used.sse(w, small)).isEqualTo(s2);
    }

    @Test
    void gradientVanishesAtAPerfectFit() {
        // targets produced by the network itself: SSE 0 and gradient 0 exactly
        Rng rng = Rng.seeded(23);
        Topology t = Nets.randomTopology(rng, 3, 0.8, true);
        double[] w = Nets.randomParams(t, 0.8, rng);
        PatternSet in = Nets.randomPatterns(130, rng);
        double[][] out = new double[4][130];
        new BatchKernel(t).forward(w, in.inputs(), 130, out);
        PatternSet fit = PatternSet.of(in.inputs(), out, new boolean[130]);
        double[] g = new double[t.parameterCount()];

        double sse = new BatchKernel(t).gradient(w, fit, g);

        assertThat(sse).isZero();
        assertThat(g).containsOnly(0.0);
    }

    /** d(SSE/2)/dw_i by the fourth-order central difference. */
    private static double fivePoint(BatchKernel k, double[] w, PatternSet set, int i, double h) {
        double[] p = w.clone();
        double x = w[i];
        p[i] = x + h;
        double f1 = k.sse(p, set) / 2;
        p[i] = x - h;
        double fm1 = k.sse(p, set) / 2;
        p[i] = x + 2 * h;
        double f2 = k.sse(p, set) / 2;
        p[i] = x - 2 * h;
        double fm2 = k.sse(p, set) / 2;
        return (fm2 - 8 * fm1 + 8 * f1 - f2) / (12 * h);
    }
}
