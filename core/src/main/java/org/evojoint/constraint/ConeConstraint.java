package org.evojoint.constraint;

import org.evojoint.quaternion.Vec3;

/**
 * The "regular" constraint of the paper: directions within {@code radius} of {@code center}.
 *
 * <p>The nearest boundary point of {@code u} lies on the great circle through {@code center} and {@code u}, at
 * angle {@code radius} from the centre on {@code u}'s side: {@code cos(r) c + sin(r) t} with {@code t} the unit
 * tangent from {@code c} towards {@code u}. It is not unique when {@code u} is the centre or its antipode.
 */
public final class ConeConstraint implements Constraint {

    private final Vec3 center;
    private final double radius;
    private final double cosR, sinR;

    private ConeConstraint(Vec3 center, double radius) {
        this.center = center;
        this.radius = radius;
        this.cosR = Math.cos(radius);
        this.sinR = Math.sin(radius);
    }

    /**
     * A cone about {@code center} (normalised here) with the given radius in degrees, strictly between 0 and
     * 180 (a zero cone has no interior; a 180-degree one has no boundary).
     */
    public static ConeConstraint ofDegrees(Vec3 center, double radiusDeg) {
        if (!center.isFinite() || center.norm() == 0) {
            throw new InvalidConstraintException("the cone centre " + center + " is not a direction");
        }
        if (!(radiusDeg > 0 && radiusDeg < 180)) {
            throw new InvalidConstraintException(
                    "the cone radius must be strictly between 0 and 180 degrees, got " + radiusDeg);
        }
        return new ConeConstraint(center.normalize(), Math.toRadians(radiusDeg));
    }

    @Override
    public String type() {
        return "cone";
    }

    @Override
    public Vec3 center() {
        return center;
    }

    /** The radius in radians. */
    public double radius() {
        return radius;
    }

    public double radiusDegrees() {
        return Math.toDegrees(radius);
    }

    /** The angle in radians between {@code u} and the centre. */
    private double angleFromCenter(double x, double y, double z) {
        double cx = center.y() * z - center.z() * y;
        double cy = center.z() * x - center.x() * z;
        double cz = center.x() * y - center.y() * x;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), center.x() * x + center.y() * y + center.z() * z);
    }

    @Override
    public boolean contains(double x, double y, double z) {
        return angleFromCenter(x, y, z) <= radius + BOUNDARY_TOLERANCE;
    }

    @Override
    public boolean contains(double x, double y, double z, BoundaryQuery near) {
        return contains(x, y, z);
    }

    @Override
    public void nearestBoundary(double x, double y, double z, BoundaryQuery out) {
        double d = center.x() * x + center.y() * y + center.z() * z;
        // tangent at the centre towards u: the component of u perpendicular to the centre
        double tx = x - d * center.x(), ty = y - d * center.y(), tz = z - d * center.z();
        double tn = Math.sqrt(tx * tx + ty * ty + tz * tz);
        if (tn <= TIE_TOLERANCE) {
            // u is the centre or its antipode: every boundary point is equally near
            Vec3 t = center.anyPerpendicular();
            out.set(cosR * center.x() + sinR * t.x(), cosR * center.y() + sinR * t.y(),
                    cosR * center.z() + sinR * t.z(), d > 0 ? radius : Math.PI - radius, false);
            return;
        }
        tx /= tn;
        ty /= tn;
        tz /= tn;
        double angle = Math.atan2(tn, d);
        out.set(cosR * center.x() + sinR * tx, cosR * center.y() + sinR * ty, cosR * center.z() + sinR * tz,
                Math.abs(angle - radius), true);
    }

    @Override
    public String toString() {
        // rounded to 1e-9 degree for display: the radius is kept in radians, and 60 degrees comes back as 59.99999999999999
        return "cone(center " + center + ", radius " + Math.round(radiusDegrees() * 1e9) / 1e9 + " deg)";
    }
}
