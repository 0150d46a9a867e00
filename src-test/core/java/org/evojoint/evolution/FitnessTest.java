package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** {@code F = a1 / (1 + SSE) + a2 / (1 + links)} with {@code a1 = 1 - a2}. */
class FitnessTest {

    @Test
    void tableOneWeighting() {
        Fitness f = new Fitness(0.01);

        assertThat(f.of(1, 9)).isCloseTo(0.99 / 2 + 0.01 / 10, within(1e-16));      // 0.496
        assertThat(f.of(0, 0)).isCloseTo(1.0, within(1e-16));
        assertThat(f.of(3, 372)).isCloseTo(0.99 / 4 + 0.01 / 373, within(1e-16));
        assertThat(f.of(Double.MAX_VALUE, 19)).isCloseTo(0.01 / 20, within(1e-16));
    }

    @Test
    void theWeightsSumToOne() {
        for (double a2 : new double[] {0, 0.01, 0.25, 0.5, 1}) {
            Fitness f = new Fitness(a2);
            assertThat(f.of(0, 0)).as("a1 + a2 with a perfect, linkless net").isCloseTo(1.0, within(1e-15));
            assertThat(f.of(1, 1)).isCloseTo(0.5, within(1e-15));
        }
        assertThat(new Fitness(0).of(4, 1000)).isEqualTo(0.2);
        assertThat(new Fitness(1).of(4, 3)).isEqualTo(0.25);
    }

    @Test
    void lowerErrorAndFewerLinksAreFitter() {
        Fitness f = new Fitness(0.01);

        assertThat(f.of(0.5, 50)).isGreaterThan(f.of(0.6, 50));
        assertThat(f.of(0.5, 50)).isGreaterThan(f.of(0.5, 51));
        // a2 = 0.01: one link less never outweighs a visibly worse SSE
        assertThat(f.of(0.5, 100)).isGreaterThan(f.of(0.6, 1));
    }

    @Test
    void weightsOutsideTheUnitIntervalAreRefused() {
        for (double bad : new double[] {-0.01, 1.01, Double.NaN}) {
            assertThatThrownBy(() -> new Fitness(bad)).isInstanceOf(IllegalArgumentException.class);
        }
    }
}
