package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.stream.Stream;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.testing.Samples;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Targets and validity flags agree with the joint's exact correction. */
class DatasetTargetTest {

    private static final double EPS = 1e-12;

    static Stream<Arguments> jointsAndModes() {
        return Stream.of(Samples.REGULAR, Samples.IRREGULAR).flatMap(sample -> {
            RunConfig c = ConfigReader.read(Samples.file(sample));
            return Stream.of(new SamplerSpec.Swing(), new SamplerSpec.Uniform()).flatMap(sampler ->
                    Stream.of(HemisphereMode.values()).map(mode -> Arguments.of(sample, c.joint(), sampler, mode)));
        });
    }

    private static PatternSet generate(Joint joint, SamplerSpec sampler, HemisphereMode mode, TargetKind target) {
        return DatasetGenerator.generate(joint, Fixtures.spec(sampler, 1500, 0, 0, mode, target, 31)).train();
    }

    @ParameterizedTest(name = "{0} {2} {3}")
    @MethodSource("jointsAndModes")
    void correctionTargetIsIdentityWhenValidAndTheExactCorrectionOtherwise(String sample, Joint joint,
                                                                         SamplerSpec sampler, HemisphereMode mode) {
        PatternSet set = generate(joint, sampler, mode, TargetKind.CORRECTION);
        int valid = 0;

        for (int i = 0; i < set.size(); i++) {
            Quaternion q = set.input(i), k = set.target(i);
            assertThat(set.valid(i)).isEqualTo(joint.isValid(q));
            if (set.valid(i)) {
                valid++;
                assertThat(k).isEqualTo(Quaternion.IDENTITY);
                continue;
            }
            Correction c = joint.correct(q);
            assertThat(c.unique()).isTrue();
            assertThat(k.equals(c.correction(), EPS)).as("pattern %d: %s vs %s", i, k, c.correction()).isTrue();
            // the correction is a property of the rotation, not of the quaternion's sign
            assertThat(k.equals(joint.correct(q.negate()).correction(), EPS)).isTrue();
            assertThat(k.w()).isGreaterThanOrEqualTo(0);
            assertThat(joint.isValid(k.multiply(q).normalize())).isTrue();
        }
        assertThat(valid).as("both classes present").isBetween(1, set.size() - 1);
    }

    @ParameterizedTest(name = "{0} {2} {3}")
    @MethodSource("jointsAndModes")
    void correctedTargetIsKTimesQOnTheInputsSide(String sample, Joint joint, SamplerSpec sampler,
                                                HemisphereMode mode) {
        PatternSet set = generate(joint, sampler, mode, TargetKind.CORRECTED);

        for (int i = 0; i < set.size(); i++) {
            Quaternion q = set.input(i), target = set.target(i);
            Correction c = joint.correct(q);
            assertThat(set.valid(i)).isEqualTo(c.valid());
            assertThat(target.dot(q)).isGreaterThanOrEqualTo(0);
            assertThat(target.norm()).isCloseTo(1, within(1e-14));
            if (set.valid(i)) {
                assertThat(target.equals(q, 0)).as("valid inputs are their own target").isTrue();
                continue;
            }
            assertThat(target.equals(c.correction().multiply(q), EPS)).as("pattern %d", i).isTrue();
            Correction again = joint.correct(target.normalize());
            assertThat(again.valid()).as("the target is valid").isTrue();
            assertThat(Quaternion.geodesicAngle(q, target)).isCloseTo(c.distance(), within(1e-9));
        }
    }

    @ParameterizedTest(name = "{0} {2} {3}")
    @MethodSource("jointsAndModes")
    void bothTargetKindsSeeTheSameInputs(String sample, Joint joint, SamplerSpec sampler, HemisphereMode mode) {
        PatternSet correction = generate(joint, sampler, mode, TargetKind.CORRECTION);
        PatternSet corrected = generate(joint, sampler, mode, TargetKind.CORRECTED);

        assertThat(corrected.inputs()).isDeepEqualTo(correction.inputs());
        for (int i = 0; i < corrected.size(); i++) {
            assertThat(corrected.target(i).equals(correction.target(i).multiply(corrected.input(i)), 0)).isTrue();
        }
    }

    @ParameterizedTest(name = "{0} {2} {3}")
    @MethodSource("jointsAndModes")
    void theTargetKindIsRecognisedFromTheValidPatterns(String sample, Joint joint, SamplerSpec sampler,
                                                      HemisphereMode mode) {
        assertThat(generate(joint, sampler, mode, TargetKind.CORRECTION).inferTarget()).isEqualTo(TargetKind.CORRECTION);
        assertThat(generate(joint, sampler, mode, TargetKind.CORRECTED).inferTarget()).isEqualTo(TargetKind.CORRECTED);
    }

    @org.junit.jupiter.api.Test
    void withoutValidPatternsTheTargetKindIsUnknown() {
        double[][] in = {{0.5}, {0.5}, {0.5}, {0.5}}, out = {{0.9}, {0.1}, {0.1}, {0.1}};
        assertThat(PatternSet.of(in, out, new boolean[] {false}).inferTarget()).isNull();
        assertThat(PatternSet.empty().inferTarget()).isNull();
    }
}
