package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.OptionalDouble;
import java.util.SplittableRandom;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.evojoint.training.WeightInit;
import org.junit.jupiter.api.Test;

/**
 * The library's correction: the batch path (batch kernel) and the single path (query evaluator) agree bit for bit
 * in both input modes and for both targets; a swing-mode net corrects any orientation as it corrects its swing;
 * and a net trained on swings corrects uniformly random rotations about as well as swings in swing mode, and
 * badly when fed the rotation itself (issue 6, section 5).
 */
class NetworkCorrectorTest {

    private static final ConstraintConfig CONE = new ConstraintConfig.Cone(Vec3.Y, 20);
    private static final ConstraintConfig POLYGON = new ConstraintConfig.Polygon(Vec3.Y, List.of(
            new Vec3(0.5, 1, 0.5), new Vec3(-0.5, 1, 0.5), new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5)));

    private static double[][] rotations(SplittableRandom rnd, int n) {
        double[][] q = new double[4][n];
        for (int i = 0; i < n; i++) {
            Quaternion r = Sampling.rotation(rnd);
            q[0][i] = r.w();
            q[1][i] = r.x();
            q[2][i] = r.y();
            q[3][i] = r.z();
        }
        return q;
    }

    private static Quaternion row(double[][] q, int i) {
        return new Quaternion(q[0][i], q[1][i], q[2][i], q[3][i]);
    }

    @Test
    void theBatchAndTheSinglePathGiveTheSameBits() {
        SplittableRandom rnd = new SplittableRandom(61);
        int n = 700; // several tiles and a partial one
        double[][] q = rotations(rnd, n);
        for (int k = 0; k < 12; k++) {
            Rng rng = Rng.seeded(k);
            Topology t = Nets.randomTopology(rng, 1 + k, 0.6, k % 2 == 0);
            Network net = Network.of(t, Nets.randomParams(t, 2, rng));
            TargetKind target = TargetKind.values()[k % 3];
            InputMode mode = InputMode.values()[(k / 2) % 3];
            NetFile nf = new NetFile(net, target, mode, k < 4 ? Vec3.Y : new Vec3(0.2, 1, -0.3), k % 3 == 0 ? POLYGON
                    : new ConstraintConfig.Cone(k < 4 ? Vec3.Y : new Vec3(0.2, 1, -0.3), 25), null);
            NetworkCorrector batch = new NetworkCorrector(nf), single = new NetworkCorrector(nf);

            double[][] corrected = new double[4][n];
            batch.correct(q, n, corrected);
            CorrectionComparison[] compared = new CorrectionComparison[n];
            batch.compare(q, n, compared);

            for (int i = 0; i < n; i++) {
                CorrectionComparison alone = single.compare(row(q, i));
                assertThat(row(corrected, i)).as("net %d (%s, %s), row %d", k, target, mode, i)
                        .isEqualTo(single.correct(row(q, i))).isEqualTo(alone.netCorrected());
                assertThat(compared[i]).isEqualTo(alone);
            }
        }
    }

    /**
     * A net trained on the canonical target hemisphere: both paths put its corrected orientations on the sheet
     * {@code w >= 0}, the same rotations (and, where they have {@code w >= 0}, the same bits) as the same network
     * labelled with the input's hemisphere.
     */
    @Test
    void aCanonicalNetsCorrectedOrientationsAreOnItsSheet() {
        SplittableRandom rnd = new SplittableRandom(63);
        int n = 300;
        double[][] q = rotations(rnd, n);
        int flipped = 0;
        for (int k = 0; k < 4; k++) {
            Rng rng = Rng.seeded(100 + k);
            Topology t = Nets.randomTopology(rng, 3 + k, 0.6, false);
            Network net = Network.of(t, Nets.randomParams(t, 2, rng));
            TargetKind target = TargetKind.values()[k % 2];
            InputMode mode = InputMode.values()[k / 2];
            NetworkCorrector canonical = new NetworkCorrector(new NetFile(net, target, TargetHemisphere.CANONICAL,
                    mode, Vec3.Y, POLYGON, null));
            NetworkCorrector input = new NetworkCorrector(new NetFile(net, target, mode, Vec3.Y, POLYGON, null));
            double[][] batch = new double[4][n], today = new double[4][n];
            canonical.correct(q, n, batch);
            input.correct(q, n, today);
            for (int i = 0; i < n; i++) {
                Quaternion c = row(batch, i), before = row(today, i);
                assertThat(c).isEqualTo(canonical.correct(row(q, i))).isEqualTo(canonical.compare(row(q, i))
                        .netCorrected());
                assertThat(c.w()).isGreaterThanOrEqualTo(0);
                assertThat(c).isEqualTo(before.w() >= 0 ? before : before.negate());
                flipped += before.w() < 0 ? 1 : 0;
            }
        }
        assertThat(flipped).isPositive();
    }

    @Test
    void aSwingModeNetCorrectsAnOrientationAsItCorrectsItsSwing() {
        SplittableRandom rnd = new SplittableRandom(62);
        Vec3 a = new Vec3(0.3, 0.9, 0.1).normalize();
        for (TargetKind target : TargetKind.values()) {
            Rng rng = Rng.seeded(target.ordinal());
            Topology t = Nets.randomTopology(rng, 5, 0.7, false);
            NetFile nf = new NetFile(Network.of(t, Nets.randomParams(t, 2, rng)), target, InputMode.SWING, a,
                    new ConstraintConfig.Cone(a, 30), null);
            NetworkCorrector c = new NetworkCorrector(nf);
            for (int k = 0; k < 2000; k++) {
                Quaternion q = Sampling.rotation(rnd);
                Quaternion s = q.swingTwist(a).swing().canonical();

                CorrectionComparison ofQ = c.compare(q), ofS = c.compare(s);

                // the correction of q is the correction of its swing, applied to q
                assertThat(ofQ.netCorrection().sameRotation(ofS.netCorrection(), 1e-12)).as("%s, q %s", target, q)
                        .isTrue();
                assertThat(ofQ.netCorrected().sameRotation(ofS.netCorrection().multiply(q), 1e-12)).isTrue();
                // and the exact correction behaves the same way, so the errors agree
                assertThat(ofQ.angleDeg()).isCloseTo(ofS.angleDeg(), org.assertj.core.data.Offset.offset(1e-9));
                assertThat(ofQ.endpointDistance()).isCloseTo(ofS.endpointDistance(),
                        org.assertj.core.data.Offset.offset(1e-12));
            }
        }
    }

    @Test
    void aNetTrainedOnSwingsCorrectsRandomRotationsInSwingModeButNotFedThemRaw() {
        Joint joint = new Joint(Limb.along(Vec3.Y), CONE.build());
        for (TargetKind target : TargetKind.values()) {
            DatasetSpec swings = new DatasetSpec(new SamplerSpec.Swing(), 600, 0, 2000, HemisphereMode.AS_SAMPLED,
                    target, OptionalDouble.empty(), 3);
            var data = DatasetGenerator.generate(joint, swings);
            Topology t = Topology.layered(4, 6, 4, Activation.LOGISTIC, Activation.IDENTITY);
            double[] w0 = WeightInit.initialize(t, WeightInit.UNIFORM, 0.1, Rng.seeded(5));
            Network net = Network.of(t, TrainingConfig.DEFAULT.trainer().train(t, w0, data.train(), 300, 0.1).params());
            PatternSet uniform = DatasetGenerator.generate(joint, new DatasetSpec(new SamplerSpec.Uniform(), 1, 0, 2000,
                    HemisphereMode.AS_SAMPLED, target, OptionalDouble.empty(), 4)).test();

            ErrorReport onSwings = Metrics.evaluate(net, data.test(), target, InputMode.SWING, Vec3.Y, 1);
            ErrorReport swingMode = Metrics.evaluate(net, uniform, target, InputMode.SWING, Vec3.Y, 1);
            ErrorReport raw = Metrics.evaluate(net, uniform, target, InputMode.QUATERNION, Vec3.Y, 1);

            System.out.printf("trained on swings (%s): mean angular error %.3f deg on swings, %.3f deg on uniform"
                    + " rotations in swing mode, %.3f deg fed them raw%n", target.label(), onSwings.meanAngularDeg(),
                    swingMode.meanAngularDeg(), raw.meanAngularDeg());
            assertThat(swingMode.meanAngularDeg()).isLessThan(1.5 * onSwings.meanAngularDeg());
            assertThat(swingMode.meanPythagorean()).isLessThan(1.5 * onSwings.meanPythagorean());
            assertThat(raw.meanAngularDeg()).isGreaterThan(5 * swingMode.meanAngularDeg());
        }
    }
}
