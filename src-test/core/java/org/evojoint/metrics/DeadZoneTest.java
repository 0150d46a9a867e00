package org.evojoint.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;

import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The smooth dead zone: its ramp is exactly 0 and 1 outside the zone, continuous with a continuous slope at both
 * ends, and it turns a correction about the same axis by {@code s(theta) theta}, checked against an axis-angle
 * construction; the percentile and the calibration against hand computations.
 */
class DeadZoneTest {

    private static final DeadZone ZONE = new DeadZone(2, 6);

    @Test
    void theRampIsExactlyZeroUpToTheStartAndExactlyOneFromTheEnd() {
        for (double deg : new double[] {0, 0.5, 1.999999, 2}) {
            assertThat(ZONE.ramp(Math.toRadians(deg))).as("%s deg", deg).isEqualTo(0.0);
        }
        for (double deg : new double[] {6, 6.000001, 30, 180}) {
            assertThat(ZONE.ramp(Math.toRadians(deg))).as("%s deg", deg).isEqualTo(1.0);
        }
        assertThat(ZONE.ramp(Math.toRadians(4))).isCloseTo(0.5, within(1e-15)); // the smoothstep's middle
        assertThat(ZONE.ramp(Math.toRadians(3))).isCloseTo(0.25 * 0.25 * (3 - 0.5), within(1e-15));
        assertThat(DeadZone.NONE.ramp(0)).isEqualTo(1.0);
        assertThat(DeadZone.NONE.active()).isFalse();
    }

    @Test
    void theRampAndTheTurnItGivesAreContinuousWithContinuousSlopes() {
        double t0 = Math.toRadians(2), t1 = Math.toRadians(6), e = 1e-7;
        // values meet at the ends
        assertThat(ZONE.ramp(t0 + e)).isCloseTo(0, within(1e-10)); // 3 t^2, t = 1.4e-6
        assertThat(ZONE.ramp(t1 - e)).isCloseTo(1, within(1e-10));
        // slope of s: 0 outside, and tending to 0 inside both ends (6 t / (t1 - t0) at the start)
        double h = 1e-9;
        assertThat((ZONE.ramp(t0 + 2 * h) - ZONE.ramp(t0 + h)) / h).isCloseTo(0, within(1e-5));
        assertThat((ZONE.ramp(t1 - h) - ZONE.ramp(t1 - 2 * h)) / h).isCloseTo(0, within(1e-5));
        // slope of the turn s(theta) theta: 0 below the start, 1 above the end, and so on the inner sides too
        assertThat(slope(t0 + h, h)).isCloseTo(0, within(1e-5));
        assertThat(slope(t1 - 2 * h, h)).isCloseTo(1, within(1e-5));
        assertThat(slope(t1 + h, h)).isCloseTo(1, within(1e-5));
        // monotone between
        double last = 0;
        for (int i = 0; i <= 1000; i++) {
            double s = ZONE.ramp(t0 + (t1 - t0) * i / 1000);
            assertThat(s).isGreaterThanOrEqualTo(last);
            last = s;
        }
    }

    private static double slope(double theta, double e) {
        return ((theta + e) * ZONE.ramp(theta + e) - theta * ZONE.ramp(theta)) / e;
    }

    @Test
    void aCorrectionTurnsAboutItsAxisByTheRampTimesItsAngle() {
        SplittableRandom rnd = new SplittableRandom(5);
        for (int i = 0; i < 2000; i++) {
            Vec3 axis = Sampling.unitVector(rnd);
            double theta = Math.toRadians(rnd.nextDouble(0, 9));
            Quaternion k = Quaternion.fromAxisAngle(axis, theta);
            if (rnd.nextBoolean()) {
                k = k.negate(); // the other quaternion of the rotation: the result stays on its side
            }
            double[] z = k.toArray();
            double turn = ZONE.applyToCorrection(z);
            double s = ZONE.ramp(theta);
            Quaternion expected = Quaternion.fromAxisAngle(axis, s * theta);
            expected = k.w() < 0 ? expected.negate() : expected;
            assertThat(turn).isCloseTo(s * theta, within(1e-12));
            assertThat(Quaternion.of(z, 0).equals(expected, 1e-12)).as("theta %s, s %s: %s against %s",
                    Math.toDegrees(theta), s, Quaternion.of(z, 0), expected).isTrue();
            if (s == 1) {
                assertThat(z).containsExactly(k.toArray()); // bit for bit
            }
            if (s == 0) {
                assertThat(z).containsExactly(k.w() < 0 ? -1 : 1, 0, 0, 0);
            }
        }
    }

    @Test
    void aCorrectedOutputIsZonedThroughItsCorrection() {
        SplittableRandom rnd = new SplittableRandom(6);
        for (int i = 0; i < 500; i++) {
            Quaternion s = Sampling.rotation(rnd);
            Quaternion k = Quaternion.fromAxisAngle(Sampling.unitVector(rnd), Math.toRadians(rnd.nextDouble(0, 9)));
            double[] o = k.multiply(s).toArray(), zk = k.toArray();
            ZONE.applyToOutput(o, s.w(), s.x(), s.y(), s.z(), Vec3.Y, TargetKind.CORRECTED);
            ZONE.applyToCorrection(zk);
            assertThat(Quaternion.of(o, 0).equals(Quaternion.of(zk, 0).multiply(s), 1e-12)).isTrue();
            double[] c = k.toArray(), d = k.toArray();
            ZONE.applyToOutput(c, s.w(), s.x(), s.y(), s.z(), Vec3.Y, TargetKind.CORRECTION);
            ZONE.applyToCorrection(d);
            assertThat(c).containsExactly(d);
        }
        double[] o = {0.5, 0.5, 0.5, 0.5};
        DeadZone.NONE.applyToOutput(o, 1, 0, 0, 0, Vec3.Y, TargetKind.CORRECTED);
        assertThat(o).containsExactly(0.5, 0.5, 0.5, 0.5);
    }

    @Test
    void anEndpointOutputIsZonedThroughItsCorrection() {
        SplittableRandom rnd = new SplittableRandom(7);
        Vec3 a = new Vec3(1, 2, -0.5).normalize();
        for (int i = 0; i < 500; i++) {
            Quaternion s = Sampling.rotation(rnd);
            Vec3 u = s.rotate(a);
            // a direction turned from u about an axis perpendicular to it, by up to 9 degrees
            Vec3 axis = u.cross(Sampling.unitVector(rnd)).normalize();
            Quaternion k = Quaternion.fromAxisAngle(axis, Math.toRadians(rnd.nextDouble(0, 9)));
            Vec3 b = k.rotate(u);
            double[] o = {0, b.x(), b.y(), b.z()}, zk = k.toArray();
            ZONE.applyToOutput(o, s.w(), s.x(), s.y(), s.z(), a, TargetKind.ENDPOINT);
            ZONE.applyToCorrection(zk);
            Vec3 expected = Quaternion.of(zk, 0).rotate(u);
            assertThat(o[0]).isZero();
            assertThat(new Vec3(o[1], o[2], o[3]).distanceTo(expected)).isLessThan(1e-12);
        }
        // a turn beyond the zone's end leaves the output as it is, bit for bit
        Quaternion s = Quaternion.fromAxisAngle(Vec3.X, 0.3);
        Vec3 b = Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(40)).rotate(s.rotate(a));
        double[] o = {0, b.x(), b.y(), b.z()};
        ZONE.applyToOutput(o, s.w(), s.x(), s.y(), s.z(), a, TargetKind.ENDPOINT);
        assertThat(o).containsExactly(0, b.x(), b.y(), b.z());
    }

    @Test
    void badZonesAreRefused() {
        assertThatThrownBy(() -> new DeadZone(2, 2)).hasMessage("the dead zone's end (2.0 degrees) must be above its"
                + " start (2.0 degrees)");
        assertThatThrownBy(() -> new DeadZone(3, 2)).hasMessageContaining("must be above its start");
        assertThatThrownBy(() -> new DeadZone(-1, 2)).hasMessage("the dead zone must lie in [0, 180] degrees, got"
                + " -1.0 to 2.0");
        assertThatThrownBy(() -> new DeadZone(1, 181)).hasMessageContaining("[0, 180]");
        assertThatThrownBy(() -> new DeadZone(Double.NaN, 2)).hasMessageContaining("[0, 180]");
    }

    @Test
    void thePercentileInterpolatesBetweenOrderStatisticsAsNumPyDoes() {
        double[] v = {4, 1, 3, 2}; // sorted 1 2 3 4
        assertThat(DeadZone.percentile(v, 0)).isEqualTo(1.0);
        assertThat(DeadZone.percentile(v, 100)).isEqualTo(4.0);
        assertThat(DeadZone.percentile(v, 50)).isEqualTo(2.5); // r = 1.5
        assertThat(DeadZone.percentile(v, 90)).isCloseTo(3.7, within(1e-15)); // r = 2.7
        assertThat(DeadZone.percentile(new double[] {7}, 99)).isEqualTo(7.0);
        assertThat(DeadZone.percentile(new double[0], 50)).isNaN();
        assertThat(v).containsExactly(4, 1, 3, 2); // not sorted in place
        assertThatThrownBy(() -> DeadZone.percentile(v, 101)).hasMessage("a percentile must be in [0, 100], got"
                + " 101.0");
    }

    @Test
    void theCalibrationStartsAtThePercentileAndEndsAtItsMultiple() {
        double[] turns = new double[201];
        for (int i = 0; i < turns.length; i++) {
            turns[i] = Math.toRadians(0.01 * i); // 0 to 2 degrees by 0.01
        }
        DeadZone z = DeadZone.calibrate(turns, 99.5, 2);
        assertThat(z.startDeg()).isCloseTo(1.99, within(1e-12)); // r = 199: the 200th value
        assertThat(z.endDeg()).isCloseTo(3.98, within(1e-12));
        // exactly that share of the valid patterns is left alone: turns up to the start
        int alone = 0;
        for (double t : turns) {
            alone += z.ramp(t) == 0 ? 1 : 0;
        }
        assertThat(alone).isEqualTo(200);
        assertThat(DeadZone.calibrate(new double[] {Math.toRadians(120)}, 50, 2).endDeg()).isEqualTo(180.0);
        assertThatThrownBy(() -> DeadZone.calibrate(new double[0], 99, 2)).hasMessage("no valid patterns to"
                + " calibrate a dead zone on");
        assertThatThrownBy(() -> DeadZone.calibrate(turns, 99, 1)).hasMessageContaining("ratio must be above 1");
        assertThatThrownBy(() -> DeadZone.calibrate(new double[] {0, 0}, 99, 2)).hasMessageContaining("all 0");
    }

    @Test
    void aTailOfLargeTurnsDoesNotCarryTheZoneAwayFromTheBulk() {
        // 990 turns spread over 0 to 2 degrees and 10 (1 %) at 95 to 99.5 degrees: a region where the network is wrong
        double[] turns = new double[1000];
        for (int i = 0; i < 990; i++) {
            turns[i] = Math.toRadians(2.0 * i / 989);
        }
        for (int i = 0; i < 10; i++) {
            turns[990 + i] = Math.toRadians(95 + 0.5 * i);
        }
        assertThat(Math.toDegrees(DeadZone.percentile(turns, 99.5))).isGreaterThan(95); // in the tail
        double bulk = Math.toDegrees(DeadZone.percentile(turns, 90));
        assertThat(bulk).isCloseTo(2.0 * 899.1 / 989, within(1e-9)); // r = 899.1
        DeadZone z = DeadZone.calibrate(turns, 99.5, 2);
        assertThat(z.startDeg()).isCloseTo(DeadZone.TAIL_CAP * bulk, within(1e-9));
        assertThat(z.startDeg()).isCloseTo(7.273, within(1e-3));
        assertThat(z.endDeg()).isCloseTo(2 * z.startDeg(), within(1e-9));
        // the tail it cut off, for telling the user: the percentile, the bulk, and the 10 turns beyond the end
        DeadZone.Tail tail = DeadZone.tail(turns, 99.5, z).orElseThrow();
        assertThat(tail.percentileDeg()).isCloseTo(Math.toDegrees(DeadZone.percentile(turns, 99.5)), within(1e-9));
        assertThat(tail.bulkDeg()).isCloseTo(bulk, within(1e-9));
        assertThat(tail.shareBeyond()).isEqualTo(0.01);
        assertThat(DeadZone.tail(turns, 98, DeadZone.calibrate(turns, 98, 2))).isEmpty();
        // below the cap the percentile stands: 99 % of these turns are the bulk's, and its 99th percentile is in it
        assertThat(DeadZone.calibrate(turns, 98, 2).startDeg()).isCloseTo(Math.toDegrees(
                DeadZone.percentile(turns, 98)), within(1e-9)).isLessThan(2);
        // turns that are mostly exactly 0 have no bulk to cap by: the percentile stands
        double[] zeros = new double[100];
        for (int i = 95; i < 100; i++) {
            zeros[i] = Math.toRadians(1);
        }
        assertThat(DeadZone.calibrate(zeros, 99.5, 2).startDeg()).isCloseTo(1, within(1e-9));
        assertThat(DeadZone.tail(zeros, 99.5, DeadZone.calibrate(zeros, 99.5, 2))).isEmpty();
    }
}
