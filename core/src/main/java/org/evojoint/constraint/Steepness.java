package org.evojoint.constraint;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * Where the exact correction is steep or jumps: the limb directions near which a small change of the pose moves the
 * corrected endpoint by much more. The exact correction is continuous almost everywhere, but it jumps across the
 * places of the invalid region where two boundary points are equally near (between the arms of a concave polygon's
 * pocket, and on the far side of the sphere), and it turns ever faster near the direction opposite a cone's
 * centre. A network is a continuous function: near a jump it can only blend between the two sides, and its error
 * there is of the order of the jump. These are the places that limit how close any network can come.
 *
 * <p>The probe, exactly: the corrected endpoint of a direction {@code u} is {@code u} itself when the constraint
 * contains it, else its nearest boundary point. {@code u} is steep at {@code delta} when one of its eight
 * neighbours at angle {@code delta} ({@code u} turned by {@code delta} about the axis
 * {@code p1 cos(k pi/4) + p2 sin(k pi/4)}, {@code k = 0..7}, {@code p1 = u.anyPerpendicular()},
 * {@code p2 = u x p1}) has a corrected endpoint more than {@link #FACTOR} {@code delta} away (as an angle) from
 * {@code u}'s. Elsewhere the corrected endpoint moves by about as much as the direction, or less (projecting onto a
 * boundary arc or circle shrinks distances, except far from it on the sphere: near a cone's opposite point, by
 * {@code sin(radius) / sin(angle from the centre)}, which is what exceeds 4 there). Immutable; static methods only.
 */
public final class Steepness {

    /** The default distance of the probe's neighbours, degrees. */
    public static final double DEFAULT_DELTA_DEG = 2;
    /** How many times its neighbours' distance a corrected endpoint must move for its direction to be steep. */
    public static final double FACTOR = 4;

    private Steepness() {
    }

    /**
     * Whether the exact correction of {@code c} is steep at the unit direction {@code u}, probed at
     * {@code deltaRad} (in (0, pi/4)).
     */
    public static boolean steep(Constraint c, Vec3 u, double deltaRad) {
        if (!(deltaRad > 0 && deltaRad < Math.PI / 4)) {
            throw new IllegalArgumentException("the probe's distance must be in (0, 45) degrees, got "
                    + Math.toDegrees(deltaRad));
        }
        Vec3 b = corrected(c, u);
        Vec3 p1 = u.anyPerpendicular().normalize(), p2 = u.cross(p1).normalize();
        for (int k = 0; k < 8; k++) {
            double a = Math.PI * k / 4;
            Vec3 axis = p1.times(Math.cos(a)).plus(p2.times(Math.sin(a)));
            Vec3 n = Quaternion.fromAxisAngle(axis, deltaRad).rotate(u);
            if (corrected(c, n).angleTo(b) > FACTOR * deltaRad) {
                return true;
            }
        }
        return false;
    }

    /** The corrected endpoint of {@code u}: {@code u} when valid, else its nearest boundary point. */
    private static Vec3 corrected(Constraint c, Vec3 u) {
        return c.contains(u) ? u : c.nearestBoundary(u).point();
    }
}
