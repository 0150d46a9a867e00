package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code dataset.boundaryShare}: the training split has exactly {@code round(share * train)} patterns within the
 * band of the boundary, counted here independently of the constraint code; the other splits are untouched.
 */
class DatasetBoundaryFocusTest {

    private static final Vec3 OBLIQUE = new Vec3(0.3, 1, -0.2).normalize();
    /** A 40-degree cone about a centre off the limb axis, so that the limb's rest pose is not its centre. */
    private static final Joint CONE_40 = new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(OBLIQUE, 40));

    private static DatasetSpec focused(double share, double bandDeg, HemisphereMode hemisphere, long seed) {
        return DatasetSpec.builder().splits(600, 300, 400).hemisphere(hemisphere).seed(seed)
                .boundaryFocus(new BoundaryFocus(share, bandDeg)).build();
    }

    /** A cone's distance to its boundary, {@code |angle(u, centre) - radius|}, with {@code u = q a q*} by products. */
    private static double coneDistanceDeg(Quaternion q, Vec3 centre, double radiusDeg) {
        Quaternion u = q.multiply(new Quaternion(0, 0, 1, 0)).multiply(q.conjugate());
        double cos = (u.x() * centre.x() + u.y() * centre.y() + u.z() * centre.z())
                / Math.sqrt(u.x() * u.x() + u.y() * u.y() + u.z() * u.z());
        return Math.abs(Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos)))) - radiusDeg);
    }

    @ParameterizedTest(name = "share {0}, band {1} deg, hemisphere {2}")
    @CsvSource({"0.5, 10, as-sampled", "0.3, 3, both", "0.9, 20, canonical", "0.0, 10, as-sampled",
        "1.0, 5, as-sampled"})
    void theTrainingSplitHasExactlyTheShareNearTheConesBoundary(double share, double band, String hemisphere) {
        DatasetSpec spec = focused(share, band, HemisphereMode.valueOf(hemisphere.toUpperCase().replace('-', '_')), 3);
        Dataset d = DatasetGenerator.generate(CONE_40, spec);

        PatternSet train = d.train();
        assertThat(train.size()).isEqualTo(600);
        int near = 0, onTheEdge = 0;
        for (int i = 0; i < train.size(); i++) {
            double dist = coneDistanceDeg(train.input(i), OBLIQUE, 40);
            near += dist <= band ? 1 : 0;
            onTheEdge += Math.abs(dist - band) < 1e-7 ? 1 : 0;
            assertThat(train.valid(i)).isEqualTo(CONE_40.isValid(train.input(i)));
        }
        assertThat(onTheEdge).as("patterns too close to the band's edge to count independently").isZero();
        assertThat(near).isEqualTo((int) Math.round(share * 600));
        assertThat(spec.boundaryFocus().orElseThrow().countNear(CONE_40, train)).isEqualTo(near);
    }

    @Test
    void nearPatternsLieOnBothSidesOfTheBoundary() {
        Dataset d = DatasetGenerator.generate(CONE_40, focused(1.0, 10, HemisphereMode.AS_SAMPLED, 5));

        // every pattern is within 10 degrees of the boundary: inside (30 to 40 degrees out) and outside (40 to 50)
        assertThat(d.train().invalidCount()).isBetween(1, 599);
        for (int i = 0; i < d.train().size(); i++) {
            assertThat(coneDistanceDeg(d.train().input(i), OBLIQUE, 40)).isLessThanOrEqualTo(10);
        }
    }

    @Test
    void theValidationAndTestSplitsAreTheUnfocusedOnesByteForByte(@TempDir Path dir) throws Exception {
        for (HemisphereMode h : HemisphereMode.values()) {
            DatasetSpec plain = focused(0.5, 10, h, 17).toBuilder().noBoundaryFocus().build();
            Dataset without = DatasetGenerator.generate(CONE_40, plain);
            Dataset with = DatasetGenerator.generate(CONE_40, focused(0.5, 10, h, 17));
            Path a = dir.resolve(h + ".without.csv"), b = dir.resolve(h + ".with.csv");
            DatasetCsv.write(without, a);
            DatasetCsv.write(with, b);

            assertThat(lines(b, "validation,")).as(h.label()).hasSize(300).isEqualTo(lines(a, "validation,"));
            assertThat(lines(b, "test,")).as(h.label()).hasSize(400).isEqualTo(lines(a, "test,"));
            assertThat(with.validation()).isEqualTo(without.validation());
            assertThat(with.test()).isEqualTo(without.test());
            assertThat(with.train()).as("the focus changes the training split").isNotEqualTo(without.train());
        }
    }

    private static List<String> lines(Path csv, String prefix) throws Exception {
        return Files.readAllLines(csv).stream().filter(l -> l.startsWith(prefix)).toList();
    }

    @Test
    void theSameSeedGivesTheSameDatasetAndAnotherSeedAnother(@TempDir Path dir) throws Exception {
        Dataset a = DatasetGenerator.generate(CONE_40, focused(0.4, 8, HemisphereMode.BOTH, 9));
        Dataset b = DatasetGenerator.generate(CONE_40, focused(0.4, 8, HemisphereMode.BOTH, 9));
        Dataset c = DatasetGenerator.generate(CONE_40, focused(0.4, 8, HemisphereMode.BOTH, 10));
        DatasetCsv.write(a, dir.resolve("a.csv"));
        DatasetCsv.write(b, dir.resolve("b.csv"));

        assertThat(a).isEqualTo(b);
        assertThat(Files.readAllBytes(dir.resolve("a.csv"))).isEqualTo(Files.readAllBytes(dir.resolve("b.csv")));
        assertThat(c.train()).isNotEqualTo(a.train());
    }

    @Test
    void aShareOrABandOutOfRangeIsRefusedNamingItsKey() {
        assertThatThrownBy(() -> new BoundaryFocus(-0.1, 10)).isInstanceOf(InvalidValueException.class)
                .hasMessage("dataset.boundaryShare: must be in [0, 1], got -0.1");
        assertThatThrownBy(() -> new BoundaryFocus(1.5, 10))
                .hasMessage("dataset.boundaryShare: must be in [0, 1], got 1.5");
        assertThatThrownBy(() -> new BoundaryFocus(Double.NaN, 10)).hasMessageStartingWith("dataset.boundaryShare: ");
        assertThatThrownBy(() -> new BoundaryFocus(0.5, 0))
                .hasMessage("dataset.boundaryBandDeg: must be in (0, 90], got 0");
        assertThatThrownBy(() -> new BoundaryFocus(0.5, 90.5))
                .hasMessage("dataset.boundaryBandDeg: must be in (0, 90], got 90.5");
        assertThatThrownBy(() -> new BoundaryFocus(0.5, -3)).hasMessageStartingWith("dataset.boundaryBandDeg: ");
        assertThat(new BoundaryFocus(0, 90)).isEqualTo(new BoundaryFocus(0.0, 90.0));
        assertThat(BoundaryFocus.of(0.25)).isEqualTo(new BoundaryFocus(0.25, 10));
    }

    @Test
    void aBoundaryShareWithAnInvalidShareIsRefusedNamingBoth() {
        DatasetSpec.Builder b = DatasetSpec.builder().invalidShare(0.5).boundaryFocus(BoundaryFocus.of(0.5));
        InvalidValueException e = catchThrowableOfType(InvalidValueException.class, b::build);

        assertThat(e).isNotNull();
        assertThat(e.getMessage()).startsWith("dataset.boundaryShare: ").contains("dataset.invalidShare")
                .doesNotContain("\n");
        assertThat(b.unbalanced().build().boundaryFocus()).contains(BoundaryFocus.of(0.5));
        assertThat(new DatasetSpec(new SamplerSpec.Swing(), 1, 0, 0, HemisphereMode.AS_SAMPLED, TargetKind.CORRECTION,
                OptionalDouble.of(0.5), 1).boundaryFocus()).as("the shorter constructors have no focus").isEmpty();
    }

    @Test
    void aBandNoDrawReachesFailsQuicklyInOneLineNamingTheKeys() {
        long start = System.nanoTime();
        DatasetGenerator.BalancingException e = catchThrowableOfType(DatasetGenerator.BalancingException.class,
                () -> DatasetGenerator.generate(CONE_40, focused(0.999, 1e-4, HemisphereMode.AS_SAMPLED, 1)));

        assertThat((System.nanoTime() - start) / 1e9).as("seconds to give up").isLessThan(5);
        assertThat(e).isNotNull();
        assertThat(e.getMessage()).startsWith("cannot give the train split a dataset.boundaryShare of 0.999 within"
                + " dataset.boundaryBandDeg 1.0E-4: only ").contains("of draws are near the boundary",
                "draws (the limit is 2000000); widen the band or lower the share").doesNotContain("\n");
    }

    @Test
    void aBandThatHoldsNearlyEveryDrawCannotLeaveManyFarFromIt() {
        // on an 89.9-degree cone every direction but a 0.1-degree cap about the centre's antipode is within 90
        // degrees of the boundary, so a share of 0 (every pattern farther than the band) cannot be met
        Joint wide = new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(Vec3.Y, 89.9));
        DatasetGenerator.BalancingException e = catchThrowableOfType(DatasetGenerator.BalancingException.class,
                () -> DatasetGenerator.generate(wide, focused(0.0, 90, HemisphereMode.AS_SAMPLED, 1).toBuilder()
                        .sampler(new SamplerSpec.Uniform()).splits(1000, 0, 0).build()));

        assertThat(e).isNotNull();
        assertThat(e.getMessage()).contains("farther from the boundary", "narrow the band or raise the share")
                .doesNotContain("\n");
    }
}
