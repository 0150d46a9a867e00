package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.OptionalDouble;
import java.util.SplittableRandom;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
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
import org.junit.jupiter.api.Test;

/**
 * A net of input mode {@code direction} is fed the limb direction {@code (0, q a q*)} and its outputs are applied
 * to the swing, as in swing mode: a network that passes its inputs through leaves every orientation alone with the
 * endpoint target, the evaluator, the corrector's two paths and the net file agree on such nets, and a net
 * corrects an orientation with twist as it corrects its swing.
 */
class DirectionInputTest {

    private static final Vec3 AXIS = new Vec3(0.3, 0.9, 0.1).normalize();

    /** Inputs straight to outputs with weight 1 and no bias: the output is what the network is fed. */
    private static Network passThrough() {
        Topology t = Topology.layered(4, 0, 4, Activation.LOGISTIC, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()]; // the link weights first, in link order; biases 0
        for (int l = 0; l < t.linkCount(); l++) {
            p[l] = t.from(l) == t.to(l) - 4 ? 1 : 0;
        }
        return Network.of(t, p);
    }

    @Test
    void aNetworkThatPassesTheDirectionThroughLeavesEveryOrientationAlone() {
        NetFile nf = new NetFile(passThrough(), TargetKind.ENDPOINT, InputMode.DIRECTION, AXIS,
                new ConstraintConfig.Cone(AXIS, 30), null);
        NetworkCorrector c = new NetworkCorrector(nf);
        SplittableRandom rnd = new SplittableRandom(3);
        for (int k = 0; k < 2000; k++) {
            Quaternion q = Sampling.rotation(rnd);
            CorrectionComparison cmp = c.compare(q);
            assertThat(cmp.fed(AXIS).w()).isZero();
            assertThat(cmp.fed(AXIS).vector().distanceTo(q.rotate(AXIS))).isLessThan(1e-14);
            assertThat(cmp.turnDeg()).as("q %s", q).isLessThan(1e-5);
            assertThat(cmp.netCorrected().sameRotation(q, 1e-12)).isTrue();
        }
        // the same network in swing mode is fed the swing, whose (x, y, z) is no limb direction: it turns poses
        NetworkCorrector swing = new NetworkCorrector(new NetFile(passThrough(), TargetKind.ENDPOINT,
                InputMode.SWING, AXIS, new ConstraintConfig.Cone(AXIS, 30), null));
        assertThat(swing.compare(Sampling.rotation(rnd)).turnDeg()).isGreaterThan(1);
    }

    @Test
    void theEvaluatorTheCorrectorAndTheNetFileAgree() throws Exception {
        Joint joint = new Joint(Limb.along(AXIS), new ConstraintConfig.Cone(AXIS, 35).build());
        for (TargetKind target : TargetKind.values()) {
            PatternSet set = DatasetGenerator.generate(joint, new DatasetSpec(new SamplerSpec.SwingTwist(-90, 90),
                    1, 0, 400, HemisphereMode.AS_SAMPLED, target, OptionalDouble.empty(), 11)).test();
            Rng rng = Rng.seeded(20 + target.ordinal());
            Topology t = Nets.randomTopology(rng, 6, 0.7, true);
            Network net = Network.of(t, Nets.randomParams(t, 2, rng));
            NetFile nf = new NetFile(net, target, InputMode.DIRECTION, AXIS, new ConstraintConfig.Cone(AXIS, 35),
                    null);

            ErrorReport r = Metrics.evaluate(nf.network(), set, target, InputMode.DIRECTION, AXIS, 1);
            // the net file's outputs are the evaluator's network's
            assertThat(Metrics.evaluate(set, nf.outputs(set), target, InputMode.DIRECTION, AXIS, 1)).isEqualTo(r);
            NetworkCorrector c = new NetworkCorrector(nf);
            double sum = 0;
            for (int i = 0; i < set.size(); i++) {
                sum += c.compare(set.input(i)).endpointDistance();
            }
            assertThat(sum / set.size()).as(target.label()).isCloseTo(r.meanPythagorean(), within(1e-12));
            // a twisted orientation is corrected as its swing is: the network sees the same direction
            for (int i = 0; i < 50; i++) {
                Quaternion q = set.input(i), s = q.swingTwist(AXIS).swing().canonical();
                assertThat(c.compare(q).netCorrection().sameRotation(c.compare(s).netCorrection(), 1e-12)).isTrue();
            }
        }
    }
}
