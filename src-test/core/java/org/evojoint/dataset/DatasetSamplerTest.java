package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.stream.Stream;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** What each sampler produces: unit quaternions with the documented structure. */
class DatasetSamplerTest {

    private static final Vec3 OBLIQUE = new Vec3(1, -2, 3).normalize();

    static Stream<Arguments> samplersAndAxes() {
        return Stream.of(new SamplerSpec.Swing(), new SamplerSpec.SwingTwist(-180, 180),
                        new SamplerSpec.SwingTwist(-30, 60), new SamplerSpec.Uniform())
                .flatMap(s -> Stream.of(Vec3.Y, Vec3.X, OBLIQUE).map(a -> Arguments.of(s, a)));
    }

    private static PatternSet all(Vec3 axis, SamplerSpec sampler, HemisphereMode mode, int n, long seed) {
        Joint joint = Fixtures.cone(axis, 20);
        return DatasetGenerator.generate(joint, Fixtures.spec(sampler, n, 0, 0, mode, TargetKind.CORRECTION, seed))
                .train();
    }

    @ParameterizedTest(name = "{0} about {1}")
    @MethodSource("samplersAndAxes")
    void everyInputIsUnit(SamplerSpec sampler, Vec3 axis) {
        PatternSet set = all(axis, sampler, HemisphereMode.AS_SAMPLED, 2000, 21);

        for (int i = 0; i < set.size(); i++) {
            assertThat(set.input(i).norm()).isCloseTo(1, within(1e-14));
            assertThat(set.target(i).norm()).isCloseTo(1, within(1e-14));
        }
    }

    @ParameterizedTest(name = "about {0}")
    @MethodSource("axes")
    void swingInputsHaveNonNegativeWAndNoTwistComponent(Vec3 axis) {
        PatternSet set = all(axis, new SamplerSpec.Swing(), HemisphereMode.AS_SAMPLED, 3000, 22);

        for (int i = 0; i < set.size(); i++) {
            Quaternion q = set.input(i);
            assertThat(q.w()).isGreaterThanOrEqualTo(0);
            assertThat(Fixtures.dot(q, axis)).isCloseTo(0, within(1e-15));
        }
    }

    static Stream<Vec3> axes() {
        return Stream.of(Vec3.X, Vec3.Y, Vec3.Z, OBLIQUE);
    }

    @Test
    void swingAboutYHasExactlyZeroYComponent() {
        PatternSet set = all(Vec3.Y, new SamplerSpec.Swing(), HemisphereMode.AS_SAMPLED, 2000, 23);

        for (int i = 0; i < set.size(); i++) {
            assertThat(set.input(i).y()).isEqualTo(0.0, within(0.0));
        }
    }

    @Test
    void swingEndpointsAreUniformOnTheSphere() {
        PatternSet set = all(Vec3.Y, new SamplerSpec.Swing(), HemisphereMode.AS_SAMPLED, 20000, 24);
        double[] mean = new double[3];
        int upper = 0;

        for (int i = 0; i < set.size(); i++) {
            Vec3 u = set.input(i).rotate(Vec3.Y);
            mean[0] += u.x() / set.size();
            mean[1] += u.y() / set.size();
            mean[2] += u.z() / set.size();
            if (u.y() > 0.5) {
                upper++;
            }
        }

        // each coordinate of a uniform point has variance 1/3: 5 standard errors of the mean are 0.02
        assertThat(mean).containsExactly(new double[] {0, 0, 0}, within(0.02));
        // the cap y > 1/2 holds a quarter of the sphere
        assertThat(upper / (double) set.size()).isCloseTo(0.25, within(0.015));
    }

    @Test
    void swingTwistStaysInItsTwistRange() {
        PatternSet set = all(OBLIQUE, new SamplerSpec.SwingTwist(-30, 60), HemisphereMode.AS_SAMPLED, 3000, 25);
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;

        for (int i = 0; i < set.size(); i++) {
            double twist = Math.toDegrees(set.input(i).swingTwist(OBLIQUE).twistAngle(OBLIQUE));
            lo = Math.min(lo, twist);
            hi = Math.max(hi, twist);
        }

        assertThat(lo).isBetween(-30 - 1e-9, -29.0);
        assertThat(hi).isBetween(59.0, 60 + 1e-9);
    }

    @Test
    void uniformSamplerCoversBothHemispheres() {
        PatternSet set = all(Vec3.Y, new SamplerSpec.Uniform(), HemisphereMode.AS_SAMPLED, 4000, 26);
        double meanW2 = 0;
        for (int i = 0; i < set.size(); i++) {
            meanW2 += set.input(i).w() * set.input(i).w() / set.size();
        }

        assertThat(Fixtures.negativeW(set) / (double) set.size()).isCloseTo(0.5, within(0.04));
        assertThat(meanW2).isCloseTo(0.25, within(0.015)); // E[w^2] = 1/4 on the 3-sphere
    }

    @Test
    void canonicalModeFlipsUniformInputsToNonNegativeW() {
        PatternSet sampled = all(Vec3.Y, new SamplerSpec.Uniform(), HemisphereMode.AS_SAMPLED, 3000, 27);
        PatternSet canonical = all(Vec3.Y, new SamplerSpec.Uniform(), HemisphereMode.CANONICAL, 3000, 27);

        assertThat(Fixtures.negativeW(sampled)).isGreaterThan(1000);
        assertThat(Fixtures.negativeW(canonical)).isZero();
        for (int i = 0; i < canonical.size(); i++) {
            Quaternion q = sampled.input(i);
            assertThat(canonical.input(i)).isEqualTo(q.w() < 0 ? q.negate() : q);
            assertThat(canonical.valid(i)).isEqualTo(sampled.valid(i));
        }
    }

    @Test
    void bothModeFlipsAboutHalfOfTheCanonicalSwingInputs() {
        PatternSet set = all(Vec3.Y, new SamplerSpec.Swing(), HemisphereMode.BOTH, 4000, 28);

        // binomial(4000, 1/2): standard deviation 32
        assertThat(Fixtures.negativeW(set)).isBetween(1840, 2160);
        for (int i = 0; i < set.size(); i++) {
            assertThat(set.input(i).y()).isZero(); // still a pure swing about Y, whatever the sign
        }
    }

    @Test
    void regularSampleIsMostlyInvalidAndExcludesNothing() {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(1000, 500, 1000, 1));
        double validShare = (1 - Math.cos(Math.toRadians(20))) / 2; // the cap's share of the sphere: 3.02 %

        PatternSet all = d.all();
        assertThat(1 - all.invalidShare()).isCloseTo(validShare, within(0.012)); // 3.5 standard deviations
        assertThat(all.invalidShare()).isBetween(0.95, 0.99);
        assertThat(d.totalExcluded()).isZero();
        for (Split s : Split.values()) {
            assertThat(d.excluded(s)).isZero();
        }
    }
}
