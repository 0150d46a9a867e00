package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.OptionalDouble;

import org.evojoint.config.ConfigReader;
import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.family.FamilyGenerator;
import org.evojoint.family.FamilyJoint;
import org.evojoint.family.FamilySpec;
import org.evojoint.io.InvalidValueException;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Target {@code endpoint}: the generated targets are the nearest valid limb directions {@code (0, b)}, applying them
 * gives the exact correction, dataset files of each kind are recognised, and the combination with the canonical
 * target hemisphere is refused.
 */
class EndpointTargetTest {

    @TempDir
    Path dir;

    private static DatasetSpec spec(TargetKind target, SamplerSpec sampler, HemisphereMode mode) {
        return new DatasetSpec(sampler, 150, 0, 150, mode, target, OptionalDouble.empty(), 11);
    }

    /**
     * Every joint of the default family (cones, convex and concave polygons, every limb alignment), uniform rotations
     * on both sides: {@code w} exactly 0, {@code b} the corrected orientation's endpoint and the constraint's
     * nearest boundary point, the endpoint itself, bit for bit, for a valid input; the inputs those of the other
     * kinds.
     */
    @Test
    void theTargetIsTheNearestValidDirectionOfEveryFamilyJoint() {
        int joints = 0, concave = 0, invalid = 0;
        for (FamilyJoint fj : FamilyGenerator.generate(FamilySpec.DEFAULT).joints()) {
            Joint joint = fj.joint();
            Vec3 a = joint.limb().restDirection();
            DatasetSpec s = spec(TargetKind.ENDPOINT, new SamplerSpec.Uniform(), HemisphereMode.BOTH);
            PatternSet set = DatasetGenerator.generate(joint, s).train();
            PatternSet correction = DatasetGenerator.generate(joint, s.toBuilder().target(TargetKind.CORRECTION)
                    .build()).train();
            assertThat(set.inputs()).isDeepEqualTo(correction.inputs());
            for (int i = 0; i < set.size(); i++) {
                Quaternion q = set.input(i), t = set.target(i);
                Correction c = joint.correct(q);
                Vec3 b = new Vec3(t.x(), t.y(), t.z());
                assertThat(t.w()).isEqualTo(0.0);
                assertThat(Math.abs(b.norm() - 1)).isLessThan(1e-15);
                assertThat(b.distanceTo(c.corrected().rotate(a))).as("%s pattern %d", fj.name(), i).isLessThan(1e-12);
                if (c.valid()) {
                    double[] u = new double[3];
                    QuaternionArrays.rotate(q.w(), q.x(), q.y(), q.z(), a.x(), a.y(), a.z(), u, 0);
                    assertThat(b.toArray()).containsExactly(u);
                } else {
                    assertThat(b.distanceTo(c.boundary())).isLessThan(1e-12);
                    invalid++;
                }
            }
            joints++;
            concave += fj.shape() == FamilyJoint.Shape.CONCAVE ? 1 : 0;
        }
        assertThat(joints).isGreaterThanOrEqualTo(20);
        assertThat(concave).isPositive();
        assertThat(invalid).isGreaterThan(1000);
    }

    /**
     * Outputs exactly {@code (0, b)}: the corrections are the exact ones and the endpoint error is zero, in both
     * input modes (in swing mode on twisted orientations: the correction of the swing applied to {@code q}).
     */
    @Test
    void exactEndpointOutputsGiveTheExactCorrection() {
        for (FamilyJoint fj : FamilyGenerator.generate(FamilySpec.DEFAULT).joints().subList(0, 12)) {
            Joint joint = fj.joint();
            Vec3 a = joint.limb().restDirection();
            DatasetSpec s = spec(TargetKind.ENDPOINT, new SamplerSpec.Uniform(), HemisphereMode.AS_SAMPLED);
            PatternSet set = DatasetGenerator.generate(joint, s).test();
            PatternSet corrections = DatasetGenerator.generate(joint, s.toBuilder().target(TargetKind.CORRECTION)
                    .build()).test();
            for (InputMode mode : InputMode.values()) {
                PatternSet fed = mode.trainingSet(set, TargetKind.ENDPOINT, a);
                assertThat(fed.targets()).isDeepEqualTo(set.targets()); // the swing's target is q's
                ErrorReport r = Metrics.evaluate(set, fed.targets(), TargetKind.ENDPOINT, mode, a, 1);
                assertThat(r.sse()).isZero();
                assertThat(r.maxPythagorean()).as("%s %s", fj.name(), mode).isLessThan(1e-12);
                assertThat(r.maxAngularDeg()).isLessThan(1e-9);
                assertThat(r.maxDistance4d()).isLessThan(1e-12);
                // classified as the exact corrections are (those below the threshold count as valid)
                assertThat(r.confusion()).isEqualTo(Metrics.evaluate(corrections, corrections.targets(),
                        TargetKind.CORRECTION, InputMode.QUATERNION, a, 1).confusion());
                double[] o = new double[4], k = new double[4], corrected = new double[4];
                for (int i = 0; i < set.size(); i++) {
                    Quaternion q = set.input(i), p = fed.input(i);
                    for (int c = 0; c < 4; c++) {
                        o[c] = fed.targets()[c][i];
                    }
                    Metrics.unitOutput(o, p.w(), p.x(), p.y(), p.z(), a, TargetKind.ENDPOINT);
                    Metrics.endpointCorrection(o, p.w(), p.x(), p.y(), p.z(), a, k);
                    Metrics.networkCorrected(o, q.w(), q.x(), q.y(), q.z(), p.w(), p.x(), p.y(), p.z(), a,
                            TargetKind.ENDPOINT, corrected);
                    Correction exact = joint.correct(q);
                    assertThat(Quaternion.of(k, 0).sameRotation(exact.correction(), 1e-12)).isTrue();
                    assertThat(Quaternion.of(corrected, 0).sameRotation(exact.corrected(), 1e-12)).isTrue();
                }
            }
        }
    }

    private PatternSet readBack(Joint joint, TargetKind kind, SamplerSpec sampler) throws IOException {
        Dataset d = DatasetGenerator.generate(joint, spec(kind, sampler, HemisphereMode.BOTH));
        Path f = dir.resolve(kind.label() + ".csv");
        DatasetCsv.write(d, f);
        return DatasetCsv.read(f).all();
    }

    @Test
    void aDatasetFileOfEachKindIsRecognised() throws IOException {
        for (SamplerSpec sampler : new SamplerSpec[] {new SamplerSpec.Swing(), new SamplerSpec.Uniform()}) {
            for (TargetKind kind : TargetKind.values()) {
                assertThat(readBack(Fixtures.CONE_20, kind, sampler).inferTarget()).as("%s, %s", kind,
                        sampler.label()).isEqualTo(kind);
            }
        }
    }

    @Test
    void recognitionIsExact() {
        double[][] in = {{0.6, 0.5}, {0.8, 0.5}, {0, 0.5}, {0, 0.5}};
        // a valid input with w = 0 whose target is itself fits both corrected and endpoint: undecided
        assertThat(PatternSet.of(new double[][] {{0}, {1}, {0}, {0}}, new double[][] {{0}, {1}, {0}, {0}},
                new boolean[] {true}).inferTarget()).isNull();
        // (0, b) rows: endpoint; one row with w off 0 or a direction off unit length, and it is none
        assertThat(PatternSet.of(in, new double[][] {{0, 0}, {0, 0.6}, {1, 0}, {0, 0.8}}, new boolean[] {true, false})
                .inferTarget()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(PatternSet.of(in, new double[][] {{0, 1e-17}, {0, 0.6}, {1, 0}, {0, 0.8}},
                new boolean[] {true, false}).inferTarget()).isNull();
        assertThat(PatternSet.of(in, new double[][] {{0, 0}, {0, 0.6}, {1, 0}, {0, 0.81}},
                new boolean[] {true, false}).inferTarget()).isNull();
        // a correction's valid (1, 0, 0, 0) is no direction: invalid rows with w = 0 do not make it one
        assertThat(PatternSet.of(in, new double[][] {{1, 0}, {0, 0.6}, {0, 0}, {0, 0.8}}, new boolean[] {true, false})
                .inferTarget()).isEqualTo(TargetKind.CORRECTION);
        assertThat(PatternSet.of(in, new double[][] {{0, 0}, {0, 0.6}, {1, 0}, {0, 0.8}}, new boolean[] {true, false})
                .inferTargetHemisphere(TargetKind.ENDPOINT)).isNull();
    }

    @Test
    void theCanonicalTargetHemisphereIsRefusedInOneLineNamingBothKeys() throws IOException {
        DatasetSpec.Builder b = DatasetSpec.builder().target(TargetKind.ENDPOINT)
                .targetHemisphere(TargetHemisphere.CANONICAL);
        assertThatThrownBy(b::build).isInstanceOf(InvalidValueException.class)
                .hasMessage("dataset.targetHemisphere: \"canonical\" cannot be combined with dataset.target"
                        + " \"endpoint\" (a limb direction has no second quaternion); use \"input\"");
        Path config = Files.writeString(dir.resolve("c.json"), "{\"limb\": {\"axis\": \"Y\"}, \"constraint\":"
                + " {\"type\": \"cone\", \"radiusDeg\": 20}, \"dataset\": {\"target\": \"endpoint\","
                + " \"targetHemisphere\": \"canonical\"}}");
        assertThatThrownBy(() -> ConfigReader.read(config))
                .hasMessageContaining("dataset.targetHemisphere: \"canonical\" cannot be combined with dataset.target"
                        + " \"endpoint\"")
                .hasMessageNotContaining("\n");
        assertThat(DatasetSpec.builder().target(TargetKind.ENDPOINT).build().targetHemisphere())
                .isEqualTo(TargetHemisphere.INPUT);
    }

    @Test
    void theCsvOfAnEndpointDatasetHasPureQuaternionTargets() throws IOException {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, spec(TargetKind.ENDPOINT, new SamplerSpec.Swing(),
                HemisphereMode.AS_SAMPLED));
        StringWriter w = new StringWriter();
        DatasetCsv.write(d, w);
        long rows = w.toString().lines().skip(1).filter(l -> l.split(",")[5].equals("0.0")).count();
        assertThat(rows).isEqualTo(300);
    }
}
