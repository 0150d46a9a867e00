package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** {@code invalidShare} gives exact class counts, or fails quickly and clearly when it cannot. */
class DatasetBalancingTest {

    @ParameterizedTest(name = "share {0}")
    @CsvSource({"0.5, 101, 55, 1", "0.3, 101, 55, 7", "0.0, 200, 30, 10", "1.0, 120, 33, 0", "0.97, 333, 1, 2"})
    void eachSplitHasExactlyRoundShareTimesSizeInvalidPatterns(double share, int train, int validation, int test) {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.balanced(train, validation, test, share, 41));

        for (Split s : Split.values()) {
            PatternSet set = d.split(s);
            int n = set.size();
            assertThat(n).isEqualTo(s == Split.TRAIN ? train : s == Split.VALIDATION ? validation : test);
            assertThat(set.invalidCount()).as(s.label()).isEqualTo((int) Math.round(share * n));
            for (int i = 0; i < n; i++) {
                assertThat(set.valid(i)).isEqualTo(Fixtures.CONE_20.isValid(set.input(i)));
            }
        }
    }

    @Test
    void invalidOnlyOnAnAlmostFullConeFailsQuicklyAndClearly() {
        Joint nearlyFull = Fixtures.cone(Vec3.Y, 179.9); // the invalid cap is 7.6e-7 of the sphere
        assertImpossible(nearlyFull, 1.0);
    }

    @Test
    void validOnlyOnATinyConeFailsQuicklyAndClearly() {
        Joint tiny = Fixtures.cone(Vec3.Y, 0.01); // the valid cap is 7.6e-9 of the sphere
        assertImpossible(tiny, 0.0);
    }

    private static void assertImpossible(Joint joint, double share) {
        long start = System.nanoTime();

        DatasetGenerator.BalancingException e = catchThrowableOfType(DatasetGenerator.BalancingException.class,
                () -> DatasetGenerator.generate(joint, Fixtures.balanced(1000, 500, 1000, share, 1)));

        double seconds = (System.nanoTime() - start) / 1e9;
        assertThat(e).isNotNull();
        assertThat(e.getMessage()).contains("train split", "invalid share of " + share, "draws")
                .doesNotContain("\n");
        assertThat(seconds).as("time to give up").isLessThan(5);
    }
}
