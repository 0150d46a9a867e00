package org.evojoint.constraint;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;

/**
 * A limb and the constraint on its endpoint: decides validity of orientations and computes their exact
 * corrections.
 *
 * <p>For an invalid {@code q}, let {@code b} be the boundary point nearest to the endpoint {@code u}. The
 * correction {@code k} is the minimal rotation taking {@code u} to {@code b} (axis {@code u x b}, angle
 * {@code angle(u, b)}, {@code w >= 0}), and {@code q' = k q}. No rotation by less than {@code angle(u, b)} can
 * move {@code u} into the region (a rotation by {@code theta} moves any point by at most {@code theta}), so
 * {@code q'} is the valid orientation nearest to {@code q} in SO(3).
 *
 * <p>Instances are immutable and thread-safe; {@link #newCorrector()} gives a per-thread allocation-free path.
 */
public final class Joint {

    /** Orientations whose norm differs from 1 by more than this are refused rather than silently fixed. */
    public static final double UNIT_TOLERANCE = 1e-6;

    private final Limb limb;
    private final Constraint constraint;

    public Joint(Limb limb, Constraint constraint) {
        this.limb = limb;
        this.constraint = constraint;
    }

    public Limb limb() {
        return limb;
    }

    public Constraint constraint() {
        return constraint;
    }

    public Vec3 endpoint(Quaternion q) {
        return limb.endpoint(requireUnit(q));
    }

    public boolean isValid(Quaternion q) {
        return constraint.contains(endpoint(q));
    }

    public BoundaryPoint nearestBoundaryPoint(Quaternion q) {
        return constraint.nearestBoundary(endpoint(q));
    }

    public Correction correct(Quaternion q) {
        Quaternion unit = requireUnit(q).normalize();
        Vec3 u = limb.endpoint(unit);
        BoundaryQuery near = new BoundaryQuery();
        constraint.nearestBoundary(u.x(), u.y(), u.z(), near);
        Vec3 b = new Vec3(near.x, near.y, near.z);
        if (constraint.contains(u.x(), u.y(), u.z(), near)) {
            return new Correction(true, true, Quaternion.IDENTITY, unit, u, b, near.distance);
        }
        Quaternion k = Quaternion.between(u, b);
        return new Correction(false, near.unique, k, k.multiply(unit), u, b, near.distance);
    }

    /** The corrected orientation {@code k q}. */
    public Quaternion corrected(Quaternion q) {
        return correct(q).corrected();
    }

    /** A new single-thread, allocation-free corrector for this joint. */
    public Corrector newCorrector() {
        return new Corrector();
    }

    private static Quaternion requireUnit(Quaternion q) {
        if (!q.isFinite() || !q.isUnit(UNIT_TOLERANCE)) {
            throw new IllegalArgumentException("the orientation " + q + " is not a unit quaternion (norm "
                    + q.norm() + ")");
        }
        return q;
    }

    /**
     * Allocation-free exact correction for hot loops. Not thread-safe: one per thread. Inputs must be unit
     * quaternions; the caller is responsible for that.
     */
    public final class Corrector {

        private final BoundaryQuery near = new BoundaryQuery();
        private final double[] u = new double[3];
        private boolean unique;

        private Corrector() {
        }

        /**
         * Writes the correction {@code k} of the unit orientation {@code q[qo..qo+3]} into {@code k[ko..ko+3]}
         * and returns whether {@code q} is valid. {@link #lastUnique()} then tells whether the correction of an
         * invalid {@code q} is unique.
         */
        public boolean correction(double[] q, int qo, double[] k, int ko) {
            Vec3 a = limb.restDirection();
            QuaternionArrays.rotate(q[qo], q[qo + 1], q[qo + 2], q[qo + 3], a.x(), a.y(), a.z(), u, 0);
            constraint.nearestBoundary(u[0], u[1], u[2], near);
            if (constraint.contains(u[0], u[1], u[2], near)) {
                unique = true;
                k[ko] = 1;
                k[ko + 1] = 0;
                k[ko + 2] = 0;
                k[ko + 3] = 0;
                return true;
            }
            unique = near.unique;
            QuaternionArrays.between(u[0], u[1], u[2], near.x, near.y, near.z, k, ko);
            return false;
        }

        /** Whether the last {@link #correction} had a unique nearest boundary point. */
        public boolean lastUnique() {
            return unique;
        }

        /**
         * The geodesic distance in radians from the last {@link #correction}'s endpoint to the nearest boundary
         * point: the constraints answer it on both sides of the boundary, so it is the distance for a valid
         * endpoint as well as for an invalid one.
         */
        public double lastDistance() {
            return near.distance;
        }

        /** The endpoint computed by the last {@link #correction}; a view, overwritten by the next call. */
        public double[] lastEndpoint() {
            return u;
        }
    }
}
