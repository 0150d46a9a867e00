package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.evojoint.genome.BitGenome;
import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Independent per-bit flips at the configured rate. */
class BitFlipMutationTest {

    @ParameterizedTest(name = "rate {0}")
    @ValueSource(doubles = {0.001, 0.0025, 0.05, 0.5})
    void flipsAreBinomialWithTheRate(double rate) {
        int length = 401, reps = 500;
        BitFlipMutation m = new BitFlipMutation(rate);
        Rng rng = Rng.seeded(7);
        BitGenome g = TwoPointCrossoverTest.random(length, rng);
        long flips = 0;
        long[] perPosition = new long[length];
        for (int r = 0; r < reps; r++) {
            BitGenome c = m.mutate(g, rng);
            flips += c.distance(g);
            for (int i = 0; i < length; i++) {
                if (c.get(i) != g.get(i)) {
                    perPosition[i]++;
                }
            }
        }
        double n = (double) length * reps, mean = n * rate, sd = Math.sqrt(n * rate * (1 - rate));

        assertThat((double) flips).isBetween(mean - 4.5 * sd, mean + 4.5 * sd);
        // no position is favoured: the first and last quarters flip alike
        long first = 0, last = 0;
        for (int i = 0; i < length / 4; i++) {
            first += perPosition[i];
            last += perPosition[length - 1 - i];
        }
        double q = (double) (length / 4) * reps, sdq = Math.sqrt(2 * q * rate * (1 - rate));
        assertThat((double) (first - last)).isBetween(-4.5 * sdq, 4.5 * sdq);
    }

    @Test
    void rateZeroKeepsAndRateOneComplements() {
        Rng rng = Rng.seeded(8);
        BitGenome g = TwoPointCrossoverTest.random(130, rng);

        assertThat(new BitFlipMutation(0).mutate(g, rng)).isEqualTo(g);
        BitGenome all = new BitFlipMutation(1).mutate(g, rng);
        assertThat(all.distance(g)).isEqualTo(130);
        assertThat(all.cardinality()).isEqualTo(130 - g.cardinality());
    }

    @Test
    void ratesOutsideTheUnitIntervalAreRefused() {
        for (double bad : new double[] {-0.01, 1.01, Double.NaN}) {
            assertThatThrownBy(() -> new BitFlipMutation(bad)).isInstanceOf(IllegalArgumentException.class);
        }
    }
}
