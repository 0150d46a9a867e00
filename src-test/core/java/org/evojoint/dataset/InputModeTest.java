package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** The swing fed to swing-mode nets, and the patterns they are trained on. */
class InputModeTest {

    private static Quaternion swing(Quaternion q, Vec3 a) {
        double[] s = new double[4];
        InputMode.swing(q.w(), q.x(), q.y(), q.z(), a.x(), a.y(), a.z(), s, 0);
        return Quaternion.of(s, 0);
    }

    @Test
    void theSwingMovesTheLimbAsTheOrientationDoesAndHasNoTwist() {
        SplittableRandom rnd = new SplittableRandom(6);
        for (int k = 0; k < 10_000; k++) {
            Vec3 a = k % 2 == 0 ? Vec3.Y : Sampling.unitVector(rnd);
            Quaternion q = Sampling.rotation(rnd);
            Quaternion s = swing(q, a);

            assertThat(s.w()).isGreaterThanOrEqualTo(0);
            assertThat(s.norm()).isCloseTo(1, org.assertj.core.data.Offset.offset(1e-15));
            assertThat(s.x() * a.x() + s.y() * a.y() + s.z() * a.z()).as("component along a")
                    .isCloseTo(0, org.assertj.core.data.Offset.offset(1e-15));
            assertThat(s.rotate(a).distanceTo(q.rotate(a))).isLessThan(1e-14);
            // q = s t with t a twist about a, agreeing with Quaternion.swingTwist up to sign
            Quaternion t = s.conjugate().multiply(q);
            assertThat(t.vector().cross(a).norm()).as("t turns about a").isLessThan(1e-14);
            assertThat(s.sameRotation(q.swingTwist(a).swing(), 1e-7)).isTrue();
        }
    }

    @Test
    void anOrientationWithoutTwistIsItsOwnSwingBitForBit() {
        Quaternion q = Quaternion.between(Vec3.Y, new Vec3(0.3, -0.2, 0.9).normalize());
        assertThat(q.y()).isZero();

        assertThat(swing(q, Vec3.Y)).isEqualTo(q);
        assertThat(swing(q.negate(), Vec3.Y)).as("the other hemisphere: w >= 0").isEqualTo(q);
        // any limb axis: a component along it of rounding size is no twist
        Vec3 a = new Vec3(0.5, 0.8660254038, 0).normalize();
        SplittableRandom rnd = new SplittableRandom(7);
        for (int k = 0; k < 1000; k++) {
            Quaternion s = Quaternion.between(a, Sampling.unitVector(rnd));
            assertThat(swing(s, a)).isEqualTo(s);
        }
        Quaternion twisted = q.multiply(Quaternion.fromAxisAngle(Vec3.Y, 1e-9));
        assertThat(swing(twisted, Vec3.Y)).as("a real twist, however small, is removed").isNotEqualTo(twisted);
    }

    @Test
    void swingTrainingPatternsHaveTheTargetsOfTheSwings() {
        Vec3 a = Vec3.Y;
        Joint joint = new Joint(Limb.along(a), PolygonConstraint.of(Vec3.Y, java.util.List.of(new Vec3(0.5, 1, 0.5),
                new Vec3(-0.5, 1, 0.5), new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5))));
        for (TargetKind target : TargetKind.values()) {
            DatasetSpec spec = new DatasetSpec(new SamplerSpec.Uniform(), 300, 0, 0, HemisphereMode.AS_SAMPLED, target,
                    java.util.OptionalDouble.empty(), 9);
            PatternSet set = DatasetGenerator.generate(joint, spec).train();

            PatternSet fed = InputMode.SWING.trainingSet(set, target, a);

            assertThat(InputMode.QUATERNION.trainingSet(set, target, a)).isSameAs(set);
            for (int i = 0; i < set.size(); i++) {
                Quaternion s = fed.input(i);
                assertThat(s).isEqualTo(swing(set.input(i), a));
                var exact = joint.correct(s);
                Quaternion expected = target == TargetKind.CORRECTION ? exact.correction() : exact.corrected();
                if (target == TargetKind.ENDPOINT) { // the swing's nearest valid direction: the stored one
                    Vec3 b = exact.corrected().rotate(a);
                    expected = new Quaternion(0, b.x(), b.y(), b.z());
                    assertThat(fed.target(i)).isEqualTo(set.target(i));
                }
                assertThat(fed.target(i).equals(expected, 1e-12)).as("pattern %d, %s", i, target).isTrue();
                assertThat(fed.valid(i)).isEqualTo(set.valid(i));
            }
        }
    }

    @Test
    void directionModeFeedsTheLimbDirectionOfTheSwingAndAppliesToTheSwing() {
        SplittableRandom rnd = new SplittableRandom(8);
        Vec3 a = new Vec3(0.2, 0.9, -0.3).normalize();
        int n = 500;
        double[][] q = new double[4][n];
        for (int i = 0; i < n; i++) {
            Quaternion r = Sampling.rotation(rnd);
            for (int c = 0; c < 4; c++) {
                q[c][i] = r.toArray()[c];
            }
        }
        double[][] ref = new double[4][n], swings = new double[4][n];
        InputMode.DIRECTION.netInputs(q, n, a, ref);
        InputMode.SWING.netInputs(q, n, a, swings);
        assertThat(ref).as("the reference input is the swing, bit for bit").isDeepEqualTo(swings);
        double[][] fed = InputMode.DIRECTION.encode(ref, n, a);
        double[] one = new double[4];
        for (int i = 0; i < n; i++) {
            Quaternion orientation = new Quaternion(q[0][i], q[1][i], q[2][i], q[3][i]);
            Vec3 u = orientation.rotate(a);
            assertThat(fed[0][i]).isZero();
            assertThat(new Vec3(fed[1][i], fed[2][i], fed[3][i]).distanceTo(u)).as("q a q*").isLessThan(1e-14);
            // the single path gives the batch path's bits
            InputMode.DIRECTION.netInput(q[0][i], q[1][i], q[2][i], q[3][i], a, one, 0);
            InputMode.DIRECTION.encode(one, 0, a, one, 0);
            assertThat(one).containsExactly(fed[0][i], fed[1][i], fed[2][i], fed[3][i]);
        }
        // the other modes feed the reference itself, not a copy
        assertThat(InputMode.SWING.encode(ref, n, a)).isSameAs(ref);
        assertThat(InputMode.QUATERNION.encode(q, n, a)).isSameAs(q);
    }

    @Test
    void directionModesTrainingPatternsAreTheSwingModesWithTheirInputsEncoded() {
        Joint joint = new Joint(Limb.along(Vec3.Y), PolygonConstraint.of(Vec3.Y, java.util.List.of(
                new Vec3(0.5, 1, 0.5), new Vec3(-0.5, 1, 0.5), new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5))));
        for (TargetKind target : TargetKind.values()) {
            PatternSet set = DatasetGenerator.generate(joint, new DatasetSpec(new SamplerSpec.Uniform(), 300, 0, 0,
                    HemisphereMode.AS_SAMPLED, target, java.util.OptionalDouble.empty(), 5)).train();
            PatternSet swing = InputMode.SWING.trainingSet(set, target, Vec3.Y);
            PatternSet ref = InputMode.DIRECTION.trainingSet(set, target, Vec3.Y);
            assertThat(ref).isEqualTo(swing);
            PatternSet fed = InputMode.DIRECTION.fed(ref, Vec3.Y);
            assertThat(fed.targets()).isDeepEqualTo(swing.targets());
            assertThat(fed.inputs()).isDeepEqualTo(InputMode.DIRECTION.encode(swing.inputs(), swing.size(), Vec3.Y));
            for (int i = 0; i < fed.size(); i++) {
                assertThat(fed.valid(i)).isEqualTo(set.valid(i));
            }
            assertThat(InputMode.SWING.fed(swing, Vec3.Y)).isSameAs(swing);
        }
    }
}
