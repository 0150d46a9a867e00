package org.evojoint.metrics;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;

import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * {@link DeadZone#applyToOutput} decides the poses clear of its ramp without {@code atan2}; these are the same
 * outputs, bit for bit, as the full path (written out here as it was before the shortcuts), on poses spread over
 * every turn and crowded at both thresholds, where the shortcuts must hand over to the exact test.
 */
class DeadZoneShortcutTest {

    private static final Vec3 AXIS = new Vec3(0.5, 0.8660254037844386, 0);
    private static final DeadZone[] ZONES = {new DeadZone(3.2964402438047906, 6.592880487609581),
        new DeadZone(0, 4), new DeadZone(10, 180), new DeadZone(0.01, 0.02)};

    /** The full path for an endpoint net: the correction between(u, b^), its ramp, and the turned direction. */
    static void fullEndpoint(DeadZone zone, double[] o, double[] p) {
        double[] k = new double[4];
        Metrics.endpointCorrection(o, p[0], p[1], p[2], p[3], AXIS, k);
        double vn = Math.sqrt(k[1] * k[1] + k[2] * k[2] + k[3] * k[3]);
        if (zone.ramp(2 * Math.atan2(vn, Math.abs(k[0]))) == 1) {
            return;
        }
        zone.applyToCorrection(k);
        double[] u = new double[3];
        QuaternionArrays.rotate(p[0], p[1], p[2], p[3], AXIS.x(), AXIS.y(), AXIS.z(), u, 0);
        o[0] = 0;
        QuaternionArrays.rotate(k[0], k[1], k[2], k[3], u[0], u[1], u[2], o, 1);
    }

    /** A unit quaternion turning by {@code deg} about a random axis. */
    static double[] turn(SplittableRandom r, double deg) {
        Vec3 a = new Vec3(r.nextDouble(-1, 1), r.nextDouble(-1, 1), r.nextDouble(-1, 1)).normalize();
        double h = Math.toRadians(deg) / 2, s = Math.sin(h);
        return new double[] {Math.cos(h), a.x() * s, a.y() * s, a.z() * s};
    }

    /** Turns spread over [0, 180] and crowded within a few ulps to 1e-6 degree of the zone's two thresholds. */
    static double turnDeg(SplittableRandom r, DeadZone zone, int i) {
        double edge = i % 2 == 0 ? zone.startDeg() : zone.endDeg();
        return switch (i % 5) {
            case 0 -> r.nextDouble(0, 180);
            case 1 -> Math.min(180, Math.max(0, edge + r.nextDouble(-1e-6, 1e-6)));
            case 2 -> Math.min(180, Math.max(0, edge + r.nextDouble(-1e-12, 1e-12)));
            case 3 -> Math.min(180, Math.max(0, edge + r.nextDouble(-1e-3, 1e-3)));
            default -> r.nextDouble(0, 2 * zone.endDeg());
        };
    }

    @Test
    void anEndpointOutputIsWhatTheFullPathMakesOfIt() {
        SplittableRandom r = new SplittableRandom(7);
        int decidedEarly = 0;
        for (DeadZone zone : ZONES) {
            for (int i = 0; i < 20_000; i++) {
                double[] p = turn(r, r.nextDouble(0, 360));
                double[] u = new double[3];
                QuaternionArrays.rotate(p[0], p[1], p[2], p[3], AXIS.x(), AXIS.y(), AXIS.z(), u, 0);
                // the output's direction: u turned by the wanted angle about an axis perpendicular to it
                double deg = turnDeg(r, zone, i);
                Vec3 uu = new Vec3(u[0], u[1], u[2]);
                Vec3 perp = uu.cross(new Vec3(r.nextDouble(-1, 1), r.nextDouble(-1, 1), r.nextDouble(-1, 1)))
                        .normalize();
                double h = Math.toRadians(deg) / 2;
                double[] b = new double[3];
                QuaternionArrays.rotate(Math.cos(h), perp.x() * Math.sin(h), perp.y() * Math.sin(h),
                        perp.z() * Math.sin(h), u[0], u[1], u[2], b, 0);
                double[] o = new double[4];
                o[1] = b[0];
                o[2] = b[1];
                o[3] = b[2];
                Metrics.unitOutput(o, p[0], p[1], p[2], p[3], AXIS, TargetKind.ENDPOINT);
                double[] full = o.clone(), fast = o.clone();

                fullEndpoint(zone, full, p);
                zone.applyToOutput(fast, p[0], p[1], p[2], p[3], AXIS, TargetKind.ENDPOINT);

                for (int c = 0; c < 4; c++) {
                    assertThat(Double.doubleToRawLongBits(fast[c])).as("%s, turn %s deg, component %d", zone, deg, c)
                            .isEqualTo(Double.doubleToRawLongBits(full[c]));
                }
                decidedEarly += Math.abs(deg - zone.startDeg()) > 1e-3 && Math.abs(deg - zone.endDeg()) > 1e-3 ? 1 : 0;
            }
        }
        assertThat(decidedEarly).isGreaterThan(20_000); // the shortcuts were taken, and not only the full path
    }

    @Test
    void aCorrectionOutputIsWhatApplyToCorrectionMakesOfIt() {
        SplittableRandom r = new SplittableRandom(8);
        for (DeadZone zone : ZONES) {
            for (int i = 0; i < 20_000; i++) {
                double deg = turnDeg(r, zone, i);
                double[] k = turn(r, deg);
                if (i % 3 == 0) { // the other quaternion of the rotation, and an output off unit length
                    for (int c = 0; c < 4; c++) {
                        k[c] *= -1.0000001;
                    }
                }
                double[] full = k.clone(), fast = k.clone();

                zone.applyToCorrection(full);
                zone.applyToOutput(fast, 1, 0, 0, 0, AXIS, TargetKind.CORRECTION);

                for (int c = 0; c < 4; c++) {
                    assertThat(Double.doubleToRawLongBits(fast[c])).as("%s, turn %s deg, component %d", zone, deg, c)
                            .isEqualTo(Double.doubleToRawLongBits(full[c]));
                }
            }
        }
    }
}
