package org.evojoint.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The turns of valid orientations and the errors by class, against a hand computation: outputs that are rotations
 * by known angles about Z, on valid and invalid patterns.
 */
class ValidTurnsTest {

    /** Valid patterns turned by 0.1, 0.2, 0.3, 1, 2 degrees; invalid ones by 10 and 20 degrees. */
    private static final double[] VALID_DEG = {0.1, 0.2, 0.3, 1, 2};
    private static final double[] INVALID_DEG = {10, 20};

    private static PatternSet set() {
        PatternSet.Builder b = new PatternSet.Builder(7);
        for (int i = 0; i < VALID_DEG.length; i++) {
            b.add(new double[] {1, 0, 0, 0}, new double[] {1, 0, 0, 0}, true);
        }
        for (double d : INVALID_DEG) {
            b.add(new double[] {1, 0, 0, 0}, Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(d)).toArray(), false);
        }
        return b.build();
    }

    private static double[][] outputs() {
        double[][] o = new double[4][7];
        for (int i = 0; i < 7; i++) {
            double deg = i < 5 ? VALID_DEG[i] : INVALID_DEG[i - 5];
            double[] q = Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(deg)).times(2).toArray(); // not unit
            for (int c = 0; c < 4; c++) {
                o[c][i] = q[c];
            }
        }
        return o;
    }

    @Test
    void theValidPatternsTurnsAreSummarisedAsByHand() {
        double[] turns = Metrics.turns(set(), outputs(), TargetKind.CORRECTION, InputMode.QUATERNION, Vec3.Y,
                DeadZone.NONE);
        ValidTurns t = ValidTurns.of(set(), turns);

        assertThat(t.count()).isEqualTo(5);
        assertThat(t.medianDeg()).isCloseTo(0.3, within(1e-9));
        assertThat(t.p90Deg()).isCloseTo(1 + 0.6 * (2 - 1), within(1e-9)); // r = 3.6
        assertThat(t.p99Deg()).isCloseTo(1 + 0.96, within(1e-9)); // r = 3.96
        assertThat(t.maxDeg()).isCloseTo(2, within(1e-9));
        assertThat(t.shareBelow()).isEqualTo(0.4); // 0.1 and 0.2 of 5
    }

    @Test
    void aDeadZoneZeroesTheSmallTurnsAndLeavesTheLargeOnes() {
        DeadZone zone = new DeadZone(0.5, 1.5); // 1 degree is in the ramp: s = 0.5, turned by 0.5 degree
        double[] turns = Metrics.turns(set(), outputs(), TargetKind.CORRECTION, InputMode.QUATERNION, Vec3.Y, zone);
        assertThat(Math.toDegrees(turns[0])).isEqualTo(0.0);
        assertThat(Math.toDegrees(turns[3])).isCloseTo(0.5, within(1e-9));
        assertThat(Math.toDegrees(turns[4])).isCloseTo(2, within(1e-9));
        assertThat(Math.toDegrees(turns[6])).isCloseTo(20, within(1e-9));
        ValidTurns t = ValidTurns.of(set(), turns);
        assertThat(t.shareBelow()).isEqualTo(0.6);
        assertThat(t.medianDeg()).isEqualTo(0.0);
    }

    @Test
    void theErrorsOfEachClassAreThoseOfItsPatternsAlone() {
        PatternSet set = set();
        double[][] o = outputs();
        ErrorReport invalid = Metrics.evaluateClass(set, o, false, TargetKind.CORRECTION, TargetHemisphere.INPUT,
                InputMode.QUATERNION, Vec3.Y, 1, DeadZone.NONE);
        ErrorReport valid = Metrics.evaluateClass(set, o, true, TargetKind.CORRECTION, TargetHemisphere.INPUT,
                InputMode.QUATERNION, Vec3.Y, 1, DeadZone.NONE);
        // invalid outputs equal their targets (up to length): no error; the valid ones miss by their turn
        assertThat(invalid.patterns()).isEqualTo(2);
        assertThat(invalid.meanAngularDeg()).isCloseTo(0, within(1e-6));
        assertThat(valid.patterns()).isEqualTo(5);
        assertThat(valid.meanAngularDeg()).isCloseTo((0.1 + 0.2 + 0.3 + 1 + 2) / 5, within(1e-9));
        // a turn about Z moves the limb Y by 2 sin(theta / 2)
        double py = 0;
        for (double d : VALID_DEG) {
            py += 2 * Math.sin(Math.toRadians(d) / 2);
        }
        assertThat(valid.meanPythagorean()).isCloseTo(py / 5, within(1e-12));
        assertThat(valid.confusion().falsePositive()).isEqualTo(1); // only 2 degrees is above the threshold
        ErrorReport zoned = Metrics.evaluateClass(set, o, true, TargetKind.CORRECTION, TargetHemisphere.INPUT,
                InputMode.QUATERNION, Vec3.Y, 1, new DeadZone(2.5, 5));
        assertThat(zoned.meanAngularDeg()).isEqualTo(0.0);
        // the raw measures use the zoned output at the raw length, 2: the limb scaled by 4 misses by 3
        assertThat(zoned.meanPythagoreanRaw()).isCloseTo(3, within(1e-12));
        assertThat(zoned.confusion().falsePositive()).isZero();
    }
}
