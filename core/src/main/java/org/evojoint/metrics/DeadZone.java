package org.evojoint.metrics;

import java.util.Arrays;
import java.util.Optional;

import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;

/**
 * A smooth dead zone on a network's correction: the rotation angle {@code theta} of the correction {@code k} is
 * scaled by the ramp {@code s(theta)}, which is 0 up to {@link #startDeg} (the correction becomes the identity:
 * valid poses are left alone exactly), 1 from {@link #endDeg} on (the correction is used as it is, bit for bit),
 * and the smoothstep {@code t^2 (3 - 2t)}, {@code t = (theta - start) / (end - start)}, between. The result is
 * {@code slerp(1, k, s)}: the rotation about {@code k}'s axis by {@code s(theta) theta}, a C1 function of
 * {@code theta} (its slope is 0 at the start and 1 at the end), so a corrected orientation never jumps, as a hard
 * dead zone's would by up to its width ({@code docs/valid-poses.md}).
 *
 * <p>Why the ramp is on the network's own turn: the network already says how far it would turn, and valid poses
 * are those it turns by little; the thresholds come from a calibration on the validation split
 * ({@link #calibrate}). Immutable; {@link #NONE} ({@code 0, 0}) changes nothing.
 *
 * @param startDeg the turn in degrees up to which the correction is the identity, in [0, 180]
 * @param endDeg   the turn in degrees from which the correction is unchanged, above {@code startDeg} (or both 0)
 */
public record DeadZone(double startDeg, double endDeg) {

    /** No dead zone: every correction is applied as the network gives it. */
    public static final DeadZone NONE = new DeadZone(0, 0);

    public DeadZone {
        if (!(startDeg >= 0 && endDeg <= 180)) {
            throw new IllegalArgumentException("the dead zone must lie in [0, 180] degrees, got " + startDeg
                    + " to " + endDeg);
        }
        if (!(startDeg < endDeg) && !(startDeg == 0 && endDeg == 0)) {
            // a zero-width zone is a hard threshold: the corrected orientation would jump by its width there
            throw new IllegalArgumentException("the dead zone's end (" + endDeg + " degrees) must be above its start ("
                    + startDeg + " degrees)");
        }
    }

    /** Whether this zone changes any correction. */
    public boolean active() {
        return endDeg > 0;
    }

    /** The ramp {@code s(theta)} for a turn of {@code thetaRad} radians: 0, the smoothstep, or 1. */
    public double ramp(double thetaRad) {
        double t0 = Math.toRadians(startDeg), t1 = Math.toRadians(endDeg);
        if (!active() || thetaRad >= t1) {
            return 1;
        }
        if (thetaRad <= t0) {
            return 0;
        }
        double t = (thetaRad - t0) / (t1 - t0);
        return t * t * (3 - 2 * t);
    }

    /**
     * Applies the zone to the unit correction {@code k[0..3]} in place: {@code (w, v)} with turn
     * {@code theta = 2 atan2(|v|, |w|)} becomes {@code (sign(w) cos(h), v sin(h) / |v|)} with
     * {@code h = s(theta) theta / 2}, the same rotation axis and the side of {@code k}'s {@code w} (the identity,
     * signed so, when {@code s = 0}); unchanged when {@code s = 1}.
     *
     * @return the turn of the correction after the zone, in radians
     */
    public double applyToCorrection(double[] k) {
        double vn = Math.sqrt(k[1] * k[1] + k[2] * k[2] + k[3] * k[3]);
        double theta = 2 * Math.atan2(vn, Math.abs(k[0]));
        double s = ramp(theta);
        if (s == 1) {
            return theta;
        }
        double sign = k[0] < 0 ? -1 : 1;
        if (s == 0) {
            k[0] = sign;
            k[1] = 0;
            k[2] = 0;
            k[3] = 0;
            return 0;
        }
        double h = s * theta / 2;
        double f = StrictMath.sin(h) / vn;
        k[0] = sign * StrictMath.cos(h);
        k[1] *= f;
        k[2] *= f;
        k[3] *= f;
        return 2 * h;
    }

    /**
     * Applies the zone to a network's unit output {@code o[0..3]} ({@link Metrics#unitOutput}) in place, for a
     * network fed {@code p} (the orientation, or its swing): for target {@code correction} the output is the
     * correction; for {@code corrected} the correction is {@code o p*}, and the output becomes {@code k' p}; for
     * {@code endpoint} the correction is {@code between(u, b^)} ({@link Metrics#endpointCorrection}), and the output
     * becomes {@code (0, k' u k'*)}, the direction turned by the zoned correction ({@code (0, u)} for the identity).
     * An output the zone does not change (turn at or above its end) is left as it is, bit for bit.
     */
    public void applyToOutput(double[] o, double pw, double px, double py, double pz, Vec3 limbAxis,
                              TargetKind target) {
        if (!active()) {
            return;
        }
        if (target == TargetKind.CORRECTION) {
            zoneCorrection(o);
            return;
        }
        double[] k = new double[4];
        if (target == TargetKind.ENDPOINT) {
            if (endpointDecided(o, pw, px, py, pz, limbAxis)) {
                return;
            }
            Metrics.endpointCorrection(o, pw, px, py, pz, limbAxis, k);
        } else {
            QuaternionArrays.multiply(o[0], o[1], o[2], o[3], pw, -px, -py, -pz, k, 0); // k = o p*
        }
        double vn = Math.sqrt(k[1] * k[1] + k[2] * k[2] + k[3] * k[3]);
        if (ramp(2 * Math.atan2(vn, Math.abs(k[0]))) == 1) {
            return;
        }
        applyToCorrection(k);
        if (target == TargetKind.ENDPOINT) {
            double[] u = new double[3];
            QuaternionArrays.rotate(pw, px, py, pz, limbAxis.x(), limbAxis.y(), limbAxis.z(), u, 0);
            o[0] = 0;
            QuaternionArrays.rotate(k[0], k[1], k[2], k[3], u[0], u[1], u[2], o, 1);
        } else {
            QuaternionArrays.multiply(k[0], k[1], k[2], k[3], pw, px, py, pz, o, 0);
        }
    }

    /*
     * Shortcuts for the poses clear of the ramp. The ramp's decisions take atan2, and an endpoint net's correction
     * between(u, b^) atan2, sin and cos (neither atan2 nor the arithmetic of the exact correction can be avoided
     * on the ramp): most of a zoned net's cost in batch correction, where almost every pose is either beyond the
     * zone's end (invalid) or within its start (valid). A turn's cosine tells the same without them: a turn is at
     * least `end` exactly when its cosine is at most cos(end). The margin, far above the rounding of either test,
     * leaves every pose near a threshold to the exact test, so that each shortcut gives what the full path gives,
     * bit for bit (it computes the same result by the same operations, or leaves the output as the full path does).
     */
    private static final double MARGIN = 1e-9;

    /**
     * {@link #applyToCorrection} without its turn, and without {@code atan2} where the correction is clear of the
     * ramp: the turn {@code 2 atan2(|v|, |w|)} of {@code k} is at least {@code t} exactly when
     * {@code w^2 <= cos^2(t / 2) |k|^2}.
     */
    private void zoneCorrection(double[] k) {
        double ww = k[0] * k[0], kk = ww + k[1] * k[1] + k[2] * k[2] + k[3] * k[3];
        double ce = Math.cos(Math.toRadians(endDeg) / 2), cs = Math.cos(Math.toRadians(startDeg) / 2);
        if (ww < ce * ce * kk * (1 - MARGIN)) {
            return; // beyond the end: unchanged
        }
        if (ww > cs * cs * kk * (1 + MARGIN)) { // within the start: the identity on k's side, as applyToCorrection
            k[0] = k[0] < 0 ? -1 : 1;
            k[1] = 0;
            k[2] = 0;
            k[3] = 0;
            return;
        }
        applyToCorrection(k);
    }

    /**
     * For an endpoint net's unit output {@code o}, fed {@code p}: whether the pose is clear of the ramp, and if so
     * the output made what the full path makes of it (left as it is beyond the end; within the start, the
     * direction turned by the identity, {@code (0, 1 u 1*)}, by the full path's own rotation). The turn of
     * {@code between(u, b^)} is the angle between {@code u} and {@code b^}.
     */
    private boolean endpointDecided(double[] o, double pw, double px, double py, double pz, Vec3 limbAxis) {
        double[] u = new double[3];
        QuaternionArrays.rotate(pw, px, py, pz, limbAxis.x(), limbAxis.y(), limbAxis.z(), u, 0);
        double nu = Math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        double nb = Math.sqrt(o[1] * o[1] + o[2] * o[2] + o[3] * o[3]);
        if (!(nu > 0) || !(nb > 0) || !Double.isFinite(nu * nb)) {
            return false;
        }
        double cos = (u[0] * o[1] + u[1] * o[2] + u[2] * o[3]) / (nu * nb);
        if (cos < Math.cos(Math.toRadians(endDeg)) - MARGIN) {
            return true; // beyond the end: unchanged
        }
        if (cos > Math.cos(Math.toRadians(startDeg)) + MARGIN) {
            o[0] = 0;
            QuaternionArrays.rotate(1, 0, 0, 0, u[0], u[1], u[2], o, 1);
            return true;
        }
        return false;
    }

    /**
     * How far above the bulk of the valid patterns' turns a zone may start: at most this many times their 90th
     * percentile ({@link #calibrate}).
     */
    public static final double TAIL_CAP = 4;

    /**
     * The zone calibrated on the turns (radians) of valid patterns: it starts at their {@code percentile}-th
     * percentile (linear interpolation between order statistics, as {@link #percentile} computes it), but at most at
     * {@link #TAIL_CAP} times their 90th percentile, and ends at {@code ratio} times its start; so that that share of
     * the valid patterns is left alone exactly, unless the cap binds.
     *
     * <p>Why the cap: the zone is for the network's small turns of valid poses, its noise about the identity. A
     * network that is wrong in a small part of the valid region turns the poses there by far more (one of the family's
     * 125 networks turned about 1 % of its valid poses by 90 to 100 degrees and the rest by less than 4), and a
     * percentile that falls among those turns would start the zone at 97 degrees and leave almost every invalid pose
     * uncorrected. The cap keeps the zone at the bulk and leaves those poses as the network turns them. It binds
     * rarely: on 4 of the family's 125 networks (that one, where the percentile was 47 times the 90th, and three on
     * the widest cones, where it was 4.0 to 4.8 times) and on none of the 70 networks of two other studies
     * (docs/valid-poses.md).
     */
    public static DeadZone calibrate(double[] validTurnsRad, double percentile, double ratio) {
        if (validTurnsRad.length == 0) {
            throw new IllegalArgumentException("no valid patterns to calibrate a dead zone on");
        }
        if (!(ratio > 1) || !Double.isFinite(ratio)) {
            throw new IllegalArgumentException("the dead zone's end-to-start ratio must be above 1, got " + ratio);
        }
        double bulk = percentile(validTurnsRad, 90);
        double at = percentile(validTurnsRad, percentile);
        double start = Math.toDegrees(capBinds(at, bulk) ? TAIL_CAP * bulk : at);
        if (!(start > 0)) {
            throw new IllegalArgumentException("the valid patterns' turns are all 0: no dead zone to calibrate");
        }
        return new DeadZone(start, Math.min(180, start * ratio));
    }

    /**
     * Where the {@link #TAIL_CAP} binds on the turns (radians) of valid patterns, in degrees: the
     * {@code percentile}-th percentile the zone would start at without it, the 90th percentile it caps by, and the
     * share of the turns above {@code zone}'s end (those the zone leaves as the network turns them); or empty when
     * the cap does not bind, so that {@link #calibrate} gives the percentile itself. For telling a user that the
     * network is wrong on some of the valid poses, which no zone can mend.
     */
    public static Optional<Tail> tail(double[] validTurnsRad, double percentile, DeadZone zone) {
        double bulk = percentile(validTurnsRad, 90);
        double at = percentile(validTurnsRad, percentile);
        if (!capBinds(at, bulk)) {
            return Optional.empty();
        }
        double endRad = Math.toRadians(zone.endDeg());
        long beyond = Arrays.stream(validTurnsRad).filter(t -> t > endRad).count();
        return Optional.of(new Tail(Math.toDegrees(at), Math.toDegrees(bulk),
                (double) beyond / validTurnsRad.length));
    }

    /** Whether the {@link #TAIL_CAP} lowers a start at {@code at} for turns whose 90th percentile is {@code bulk}. */
    private static boolean capBinds(double at, double bulk) {
        return bulk > 0 && at > TAIL_CAP * bulk;
    }

    /**
     * A tail of large turns of valid patterns that the {@link #TAIL_CAP} cut off ({@link #tail}).
     *
     * @param percentileDeg the percentile the zone would have started at without the cap
     * @param bulkDeg       the turns' 90th percentile
     * @param shareBeyond   the share of the turns above the zone's end, in [0, 1]
     */
    public record Tail(double percentileDeg, double bulkDeg, double shareBeyond) {
    }

    /**
     * The {@code p}-th percentile ({@code p} in [0, 100]) of {@code values}: with the values sorted as
     * {@code v_0 <= ... <= v_(n-1)} and {@code r = p (n - 1) / 100}, {@code v_floor(r)} plus the fraction
     * {@code r - floor(r)} of the step to the next one (NumPy's default, "linear").
     */
    public static double percentile(double[] values, double p) {
        if (!(p >= 0 && p <= 100)) {
            throw new IllegalArgumentException("a percentile must be in [0, 100], got " + p);
        }
        if (values.length == 0) {
            return Double.NaN;
        }
        double[] v = values.clone();
        java.util.Arrays.sort(v);
        double r = p * (v.length - 1) / 100;
        int i = (int) Math.floor(r);
        return i + 1 < v.length ? v[i] + (r - i) * (v[i + 1] - v[i]) : v[i];
    }
}
