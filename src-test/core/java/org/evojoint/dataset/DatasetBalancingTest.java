package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.OptionalDouble;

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

    /**
     * The SHA-256 of the CSV of balanced and unbalanced datasets, pinned when balancing became one quota per split
     * beside the boundary focus: the invalid share's datasets are the ones generated before, bit for bit.
     */
    @ParameterizedTest(name = "{0}")
    @CsvSource({
        "unbalanced both, -1, BOTH, 0be5e5000d231f083b20991c91e3482da6f016818dfb77a2ab1e42a69114fda7",
        "share 0.5 as-sampled, 0.5, AS_SAMPLED, 26df2516835723551864075dfef4e6fc9c8ed2ec52fab74ff248ec0b5cb4a84e",
        "share 0.2 canonical, 0.2, CANONICAL, f9ab5a0cc7585e739e997ec19e2eed35e74cdf36f60374de9c8217d9d4e13ed4"})
    void balancedDatasetsAreTheOnesGeneratedBeforeTheBoundaryFocus(String what, double share, HemisphereMode h,
                                                                   String sha256) throws Exception {
        Joint joint = Fixtures.cone(new Vec3(0.2, 1, 0.1), 35);
        DatasetSpec spec = new DatasetSpec(new SamplerSpec.Swing(), 300, 120, 90, h, TargetKind.CORRECTION,
                share < 0 ? OptionalDouble.empty() : OptionalDouble.of(share), 77);
        StringWriter w = new StringWriter();
        DatasetCsv.write(DatasetGenerator.generate(joint, spec), w);
        byte[] hash = MessageDigest.getInstance("SHA-256")
                .digest(w.toString().getBytes(StandardCharsets.UTF_8));

        assertThat(HexFormat.of().formatHex(hash)).isEqualTo(sha256);
    }
}
