package org.evojoint.training;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.junit.jupiter.api.Test;

/** Uniform and fan-in-scaled initial weights: ranges, spread and reproducibility. */
class WeightInitTest {

    @Test
    void uniformDrawsEveryParameterFromTheRange() {
        Topology t = Topology.layered(4, 200, 4, Activation.LOGISTIC, Activation.IDENTITY); // 1600 + 204 params
        double[] p = WeightInit.initialize(t, WeightInit.UNIFORM, 0.3, Rng.seeded(5));

        double min = Double.MAX_VALUE, max = -Double.MAX_VALUE, sum = 0, sq = 0;
        for (double v : p) {
            min = Math.min(min, v);
            max = Math.max(max, v);
            sum += v;
            sq += v * v;
        }
        int n = p.length;
        assertThat(min).isGreaterThanOrEqualTo(-0.3).isLessThan(-0.29);
        assertThat(max).isLessThanOrEqualTo(0.3).isGreaterThan(0.29);
        // uniform on [-a, a]: mean 0 (sd a/sqrt(3n)), mean square a^2/3
        assertThat(sum / n).isCloseTo(0, within(4 * 0.3 / Math.sqrt(3.0 * n)));
        assertThat(sq / n).isCloseTo(0.03, within(0.03 * 0.1));
    }

    @Test
    void fanInScalesEachNodesWeightsAndBias() {
        Rng rng = Rng.seeded(8);
        Topology t = Nets.randomTopology(rng, 12, 0.6, false);
        double range = 2.0;
        double[] worst = new double[t.nodeCount()];
        for (int rep = 0; rep < 200; rep++) {
            double[] p = WeightInit.initialize(t, WeightInit.FAN_IN, range, Rng.seeded(1000 + rep));
            for (int j = t.inputCount(); j < t.nodeCount(); j++) {
                int fanIn = t.inStart(j + 1) - t.inStart(j);
                double r = range / Math.sqrt(fanIn + 1.0);
                for (int l = t.inStart(j); l < t.inStart(j + 1); l++) {
                    assertThat(Math.abs(p[l])).isLessThanOrEqualTo(r);
                    worst[j] = Math.max(worst[j], Math.abs(p[l]) / r);
                }
                assertThat(Math.abs(p[t.biasIndex(j)])).isLessThanOrEqualTo(r);
                worst[j] = Math.max(worst[j], Math.abs(p[t.biasIndex(j)]) / r);
            }
        }
        for (int j = t.inputCount(); j < t.nodeCount(); j++) {
            assertThat(worst[j]).as("node %d uses its whole range", j).isGreaterThan(0.97);
        }
    }

    @Test
    void fanInOfANodeWithoutLinksIsTheFullRange() {
        // an output with no incoming links: fan-in 0, r = range
        Activation[] act = {null, null, null, null, Activation.IDENTITY, Activation.IDENTITY,
                Activation.IDENTITY, Activation.IDENTITY};
        Topology t = new Topology(4, 4, act, null, null, new int[] {0}, new int[] {4});
        double max = 0;
        for (int rep = 0; rep < 400; rep++) {
            double[] p = WeightInit.initialize(t, WeightInit.FAN_IN, 1.0, Rng.seeded(rep));
            assertThat(Math.abs(p[t.biasIndex(5)])).isLessThanOrEqualTo(1.0);
            assertThat(Math.abs(p[t.biasIndex(4)])).isLessThanOrEqualTo(1 / Math.sqrt(2));
            max = Math.max(max, Math.abs(p[t.biasIndex(5)]));
        }
        assertThat(max).isGreaterThan(1 / Math.sqrt(2));
    }

    @Test
    void theSameGeneratorStateGivesTheSameParametersInVectorOrder() {
        Topology t = Nets.randomTopology(Rng.seeded(3), 6, 0.5, false);

        double[] a = WeightInit.initialize(t, WeightInit.UNIFORM, 0.5, Rng.seeded(77));
        double[] b = WeightInit.initialize(t, WeightInit.UNIFORM, 0.5, Rng.seeded(77));

        assertThat(a).isEqualTo(b);
        Rng r = Rng.seeded(77);
        for (double v : a) {
            assertThat(v).isEqualTo(r.nextDouble(-0.5, 0.5));
        }
        assertThat(WeightInit.initialize(t, WeightInit.UNIFORM, 0.5, Rng.seeded(78))).isNotEqualTo(a);
    }
}
