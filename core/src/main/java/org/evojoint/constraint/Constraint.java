package org.evojoint.constraint;

import org.evojoint.quaternion.Vec3;

/**
 * A joint constraint on the limb endpoint direction: a region of the unit sphere, given with a centre that
 * lies inside it. All answers are exact closed-form geometry; nothing iterates or samples the boundary.
 *
 * <p>Directions passed to these methods must be unit vectors; callers normalise.
 */
public sealed interface Constraint permits ConeConstraint, PolygonConstraint {

    /**
     * Directions within this geodesic distance (radians) of the boundary count as on it, hence valid. This
     * absorbs rounding, so that a corrected orientation is valid and correcting it again is the identity.
     */
    double BOUNDARY_TOLERANCE = 1e-9;

    /**
     * Two candidate boundary points whose distances differ by no more than this (radians), and which are
     * themselves farther apart than {@link #SAME_POINT_TOLERANCE}, make the nearest point non-unique.
     */
    double TIE_TOLERANCE = 1e-12;

    /** Candidate boundary points closer than this (radians) are the same point. */
    double SAME_POINT_TOLERANCE = 1e-9;

    /** The name used in configuration files: {@code "cone"} or {@code "polygon"}. */
    String type();

    /** A direction inside the valid region, the one that identifies it. */
    Vec3 center();

    /** Whether the unit direction {@code (x, y, z)} is valid (inside, or on the boundary within tolerance). */
    boolean contains(double x, double y, double z);

    /** Fills {@code out} with the boundary point nearest to the unit direction {@code (x, y, z)}. */
    void nearestBoundary(double x, double y, double z, BoundaryQuery out);

    /**
     * Whether the unit direction is valid, given {@code near}, the result of {@link #nearestBoundary} for that
     * same direction; lets a caller that needs both answers pay for the boundary search once.
     */
    boolean contains(double x, double y, double z, BoundaryQuery near);

    default boolean contains(Vec3 u) {
        return contains(u.x(), u.y(), u.z());
    }

    default BoundaryPoint nearestBoundary(Vec3 u) {
        BoundaryQuery q = new BoundaryQuery();
        nearestBoundary(u.x(), u.y(), u.z(), q);
        return new BoundaryPoint(new Vec3(q.x, q.y, q.z), q.distance, q.unique);
    }
}
