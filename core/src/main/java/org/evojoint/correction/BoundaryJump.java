package org.evojoint.correction;

import org.evojoint.constraint.BoundaryPoint;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * How much a correction's result changes as a pose crosses the constraint's boundary: pairs of neighbouring
 * orientations on either side of it, and the angle between their two corrected orientations. A continuous
 * correction changes them by about the pair's own distance (the exact correction does); a hard threshold would
 * make them jump by its width.
 *
 * <p>The pairs, exactly: a direction {@code u} drawn uniformly on the sphere (from {@code Rng.stream(seed, 9)}),
 * its nearest boundary point {@code b} by the constraint's exact geometry, and the unit tangent {@code n} at
 * {@code b} along the great circle from {@code b} pointing out of the region (towards {@code u} when {@code u} is
 * outside, away from it when inside). The pair's endpoints are {@code b cos(delta) -+ n sin(delta)}, the
 * orientations the minimal rotations from the limb axis to them ({@link Quaternion#between}, pure swings). Pairs
 * whose inner point is not valid or whose outer point is not invalid (at a sharp corner, say), whose nearest
 * boundary point is not unique, or whose endpoints are within 1 degree of the limb's antipode (where swings are
 * ill-defined) are skipped and counted.
 *
 * @param pairs         pairs measured
 * @param skipped       draws skipped as above
 * @param deltaDeg      each point's distance from the boundary, degrees
 * @param meanNetDeg    mean angle between the network-corrected orientations of a pair, degrees
 * @param maxNetDeg     its largest value
 * @param meanExactDeg  the same for the exact correction
 * @param maxExactDeg   its largest value
 */
public record BoundaryJump(int pairs, int skipped, double deltaDeg, double meanNetDeg, double maxNetDeg,
                           double meanExactDeg, double maxExactDeg) {

    /** The default distance of each point of a pair from the boundary, in degrees. */
    public static final double DEFAULT_DELTA_DEG = 0.05;
    /** The default number of directions drawn. */
    public static final int DEFAULT_DRAWS = 2000;

    /**
     * Measures {@code corrector}'s network (as its net file applies it, dead zone included) and the exact
     * correction of its joint on pairs from {@code draws} directions.
     */
    public static BoundaryJump measure(NetworkCorrector corrector, int draws, double deltaDeg, long seed) {
        if (draws < 1) {
            throw new IllegalArgumentException("the boundary jump needs at least 1 draw, got " + draws);
        }
        if (!(deltaDeg > 0 && deltaDeg <= 5)) {
            throw new IllegalArgumentException("the boundary jump's delta must be in (0, 5] degrees, got " + deltaDeg);
        }
        Joint joint = corrector.joint();
        Constraint c = joint.constraint();
        Vec3 a = joint.limb().restDirection();
        double delta = Math.toRadians(deltaDeg), cosLimit = Math.cos(Math.toRadians(179));
        Rng rng = Rng.stream(seed, 9);
        double[][] q = new double[4][2 * draws];
        int pairs = 0, skipped = 0;
        for (int d = 0; d < draws; d++) {
            double z = rng.nextDouble(-1, 1), phi = rng.nextDouble(0, 2 * Math.PI), r = Math.sqrt(1 - z * z);
            Vec3 u = new Vec3(r * Math.cos(phi), r * Math.sin(phi), z);
            BoundaryPoint bp = c.nearestBoundary(u);
            Vec3 b = bp.point();
            Vec3 t = u.minus(b.times(u.dot(b)));
            if (!bp.unique() || t.norm() < 1e-9) {
                skipped++;
                continue;
            }
            Vec3 n = t.normalize().times(c.contains(u) ? -1 : 1);
            Vec3 in = b.times(Math.cos(delta)).minus(n.times(Math.sin(delta))).normalize();
            Vec3 out = b.times(Math.cos(delta)).plus(n.times(Math.sin(delta))).normalize();
            if (!c.contains(in) || c.contains(out) || in.dot(a) < cosLimit || out.dot(a) < cosLimit) {
                skipped++;
                continue;
            }
            put(q, 2 * pairs, Quaternion.between(a, in));
            put(q, 2 * pairs + 1, Quaternion.between(a, out));
            pairs++;
        }
        double[][] net = new double[4][2 * pairs];
        corrector.correct(q, 2 * pairs, net);
        double sumNet = 0, maxNet = 0, sumExact = 0, maxExact = 0;
        for (int p = 0; p < pairs; p++) {
            Quaternion qIn = Quaternion.of(q[0][2 * p], q[1][2 * p], q[2][2 * p], q[3][2 * p]);
            Quaternion qOut = Quaternion.of(q[0][2 * p + 1], q[1][2 * p + 1], q[2][2 * p + 1], q[3][2 * p + 1]);
            double jn = Math.toDegrees(Quaternion.geodesicAngle(
                    Quaternion.of(net[0][2 * p], net[1][2 * p], net[2][2 * p], net[3][2 * p]),
                    Quaternion.of(net[0][2 * p + 1], net[1][2 * p + 1], net[2][2 * p + 1], net[3][2 * p + 1])));
            double je = Math.toDegrees(Quaternion.geodesicAngle(joint.corrected(qIn), joint.corrected(qOut)));
            sumNet += jn;
            maxNet = Math.max(maxNet, jn);
            sumExact += je;
            maxExact = Math.max(maxExact, je);
        }
        return new BoundaryJump(pairs, skipped, deltaDeg, pairs == 0 ? Double.NaN : sumNet / pairs, maxNet,
                pairs == 0 ? Double.NaN : sumExact / pairs, maxExact);
    }

    private static void put(double[][] q, int i, Quaternion v) {
        q[0][i] = v.w();
        q[1][i] = v.x();
        q[2][i] = v.y();
        q[3][i] = v.z();
    }
}
