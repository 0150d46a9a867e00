package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.junit.jupiter.api.Test;

/**
 * Both correction paths with a dead zone: they agree bit for bit; below the zone's start the orientation is left
 * exactly as it is, above its end it is corrected exactly as without the zone, and between it is turned about the
 * network's own axis by the ramp times the network's turn.
 */
class NetworkCorrectorDeadZoneTest {

    @Test
    void bothPathsApplyTheZoneAndAgreeBitForBit() {
        SplittableRandom rnd = new SplittableRandom(71);
        int n = 600;
        double[][] q = new double[4][n];
        for (int i = 0; i < n; i++) {
            double[] r = Sampling.rotation(rnd).toArray();
            for (int c = 0; c < 4; c++) {
                q[c][i] = r[c];
            }
        }
        int below = 0, between = 0, above = 0;
        for (int k = 0; k < 4; k++) {
            Rng rng = Rng.seeded(200 + k);
            Topology t = Nets.randomTopology(rng, 2 + k, 0.6, false);
            Network net = Network.of(t, Nets.randomParams(t, 0.5, rng));
            TargetKind target = TargetKind.values()[k % 2];
            InputMode mode = InputMode.values()[k / 2];
            NetFile plain = new NetFile(net, target, mode, Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 30), null);
            NetworkCorrector without = new NetworkCorrector(plain);
            CorrectionComparison[] before = new CorrectionComparison[n];
            without.compare(q, n, before);
            double[] turns = java.util.Arrays.stream(before).mapToDouble(CorrectionComparison::turnDeg).toArray();
            DeadZone zone = new DeadZone(DeadZone.percentile(turns, 30), DeadZone.percentile(turns, 70));
            NetFile zoned = plain.withDeadZone(zone);
            NetworkCorrector batch = new NetworkCorrector(zoned), single = new NetworkCorrector(zoned);
            double[][] corrected = new double[4][n];
            batch.correct(q, n, corrected);
            CorrectionComparison[] compared = new CorrectionComparison[n];
            batch.compare(q, n, compared);
            for (int i = 0; i < n; i++) {
                Quaternion qi = new Quaternion(q[0][i], q[1][i], q[2][i], q[3][i]);
                Quaternion c = new Quaternion(corrected[0][i], corrected[1][i], corrected[2][i], corrected[3][i]);
                CorrectionComparison alone = single.compare(qi);
                assertThat(c).isEqualTo(single.correct(qi)).isEqualTo(alone.netCorrected());
                assertThat(compared[i]).isEqualTo(alone);
                double theta = Math.toRadians(before[i].turnDeg()), s = zone.ramp(theta);
                if (s == 0) {
                    below++;
                    assertThat(alone.turnDeg()).isEqualTo(0.0);
                    // exactly q for target correction; o s* q with its rounding for corrected in swing mode
                    assertThat(c.sameRotation(qi, 1e-14)).isTrue();
                    if (target == TargetKind.CORRECTION) {
                        assertThat(c.equals(qi) || c.equals(qi.negate())).isTrue();
                    }
                } else if (s == 1) {
                    above++;
                    assertThat(c).isEqualTo(before[i].netCorrected());
                } else {
                    between++;
                    Quaternion kn = before[i].netCorrection();
                    Quaternion expected = Quaternion.fromAxisAngle(kn.axis(), s * theta).multiply(qi);
                    assertThat(alone.turnDeg()).isCloseTo(Math.toDegrees(s * theta), within(1e-9));
                    assertThat(c.sameRotation(expected, 1e-12)).as("row %d", i).isTrue();
                }
            }
        }
        assertThat(below).isGreaterThan(500);
        assertThat(between).isGreaterThan(500);
        assertThat(above).isGreaterThan(500);
    }
}
