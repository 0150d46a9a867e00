package org.evojoint.cli;

import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.dataset.TargetKind;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * One orientation corrected by a network and exactly. The network's output is applied as {@link Metrics} applies
 * it (normalised, a zero output counting as the identity), so these numbers are what {@code eval} would report
 * for a one-pattern dataset.
 *
 * @param input            the unit orientation {@code q}
 * @param target           what the network outputs
 * @param output           the raw network output
 * @param netCorrection    the network's correction: its unit output (target {@code correction}), or the rotation
 *                         from {@code q} to its output, {@code o q*} (target {@code corrected})
 * @param netCorrected     the network-corrected orientation: {@code o q}, respectively {@code o}
 * @param exact            the exact correction of {@code q}
 * @param angleDeg         the geodesic angle between the network-corrected and the exact corrected orientations
 * @param endpointDistance the distance between the limb endpoints under those two orientations (the Pythagorean
 *                         error; limb length 1)
 * @param turnDeg          the angle by which the network's correction turns
 * @param thresholdDeg     the turn above which the network counts as classifying the input invalid
 * @param networkInvalid   whether the network classifies the input invalid (turn above the threshold, compared in
 *                         radians exactly as {@link Metrics#evaluate} compares it)
 */
record CorrectionComparison(Quaternion input, TargetKind target, Quaternion output, Quaternion netCorrection,
                            Quaternion netCorrected, Correction exact, double angleDeg, double endpointDistance,
                            double turnDeg, double thresholdDeg, boolean networkInvalid) {

    static CorrectionComparison of(NetFile nf, Quaternion q) {
        return of(nf, q, nf.network().newQuery(), nf.joint());
    }

    /**
     * With an evaluator of {@code nf}'s network and its joint, built once for many orientations in a row
     * ({@link NetFile#joint} builds and validates the constraint anew on every call).
     */
    static CorrectionComparison of(NetFile nf, Quaternion q, QueryEvaluator query, Joint joint) {
        double[] raw = new double[4];
        query.evaluate(q.toArray(), 0, raw, 0);
        double[] o = raw.clone();
        Metrics.unitOrIdentity(o);
        double[] corrected = new double[4];
        Metrics.networkCorrected(o, q.w(), q.x(), q.y(), q.z(), nf.target(), corrected);
        Quaternion netCorrected = Quaternion.of(corrected, 0);
        Quaternion netCorrection = nf.target() == TargetKind.CORRECTION ? Quaternion.of(o, 0)
                : netCorrected.multiply(q.conjugate());
        Correction exact = joint.correct(q);
        Vec3 a = nf.limbAxis();
        double turn = Metrics.turn(o, q.w(), q.x(), q.y(), q.z(), nf.target());
        double threshold = Metrics.DEFAULT_THRESHOLD_DEG;
        return new CorrectionComparison(q, nf.target(), Quaternion.of(raw, 0), netCorrection, netCorrected, exact,
                Math.toDegrees(Quaternion.geodesicAngle(netCorrected, exact.corrected())),
                netCorrected.rotate(a).distanceTo(exact.corrected().rotate(a)),
                Math.toDegrees(turn), threshold, turn > Math.toRadians(threshold));
    }
}
