package org.evojoint.quaternion;

/**
 * An immutable 3-vector. Directions on the unit sphere (limb endpoints, constraint centres and polygon
 * vertices) are {@code Vec3}s of unit length.
 *
 * <p>Angles between directions are computed with {@code atan2(|a x b|, a . b)}, which stays accurate for
 * nearly parallel and nearly antiparallel vectors, where {@code acos} of the dot product loses half the digits.
 */
public record Vec3(double x, double y, double z) {

    public static final Vec3 ZERO = new Vec3(0, 0, 0);
    public static final Vec3 X = new Vec3(1, 0, 0);
    public static final Vec3 Y = new Vec3(0, 1, 0);
    public static final Vec3 Z = new Vec3(0, 0, 1);

    public static Vec3 of(double x, double y, double z) {
        return new Vec3(x, y, z);
    }

    /** The principal axis named {@code "X"}, {@code "Y"} or {@code "Z"} (case-insensitive). */
    public static Vec3 axis(String name) {
        switch (name.trim().toUpperCase(java.util.Locale.ROOT)) {
            case "X": return X;
            case "Y": return Y;
            case "Z": return Z;
            default: throw new IllegalArgumentException("not an axis name: '" + name + "' (expected X, Y or Z)");
        }
    }

    public Vec3 plus(Vec3 o) {
        return new Vec3(x + o.x, y + o.y, z + o.z);
    }

    public Vec3 minus(Vec3 o) {
        return new Vec3(x - o.x, y - o.y, z - o.z);
    }

    public Vec3 times(double s) {
        return new Vec3(x * s, y * s, z * s);
    }

    public Vec3 negate() {
        return new Vec3(-x, -y, -z);
    }

    public double dot(Vec3 o) {
        return x * o.x + y * o.y + z * o.z;
    }

    public Vec3 cross(Vec3 o) {
        return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    public double norm() {
        return Math.sqrt(x * x + y * y + z * z);
    }

    public double normSquared() {
        return x * x + y * y + z * z;
    }

    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    /**
     * This vector scaled to unit length. A vector whose norm is already within 2 ulps of 1 is returned
     * unchanged, so normalising is idempotent (a resolved configuration reads back bit for bit).
     *
     * @throws IllegalArgumentException if the vector is zero or not finite: such a vector has no direction,
     *                                  and silently returning NaN would poison everything downstream
     */
    public Vec3 normalize() {
        double n = norm();
        if (!(n > 0) || !Double.isFinite(n)) {
            throw new IllegalArgumentException("cannot normalise the vector " + this + ": it has no direction");
        }
        if (Math.abs(n - 1) <= 2 * Math.ulp(1.0)) {
            return this;
        }
        return new Vec3(x / n, y / n, z / n);
    }

    /** Whether {@code |norm - 1| <= eps}. */
    public boolean isUnit(double eps) {
        return Math.abs(norm() - 1) <= eps;
    }

    /** The angle in radians, in [0, pi], between this vector and {@code o} (neither need be unit). */
    public double angleTo(Vec3 o) {
        return Math.atan2(cross(o).norm(), dot(o));
    }

    /** The Euclidean distance between the two points. */
    public double distanceTo(Vec3 o) {
        double dx = x - o.x, dy = y - o.y, dz = z - o.z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * A unit vector perpendicular to this (non-zero) vector, chosen deterministically: the cross product with
     * the principal axis along which this vector is smallest.
     */
    public Vec3 anyPerpendicular() {
        double ax = Math.abs(x), ay = Math.abs(y), az = Math.abs(z);
        Vec3 other = ax <= ay && ax <= az ? X : (ay <= az ? Y : Z);
        return cross(other).normalize();
    }

    public boolean equals(Vec3 o, double eps) {
        return Math.abs(x - o.x) <= eps && Math.abs(y - o.y) <= eps && Math.abs(z - o.z) <= eps;
    }

    public double[] toArray() {
        return new double[] {x, y, z};
    }

    @Override
    public String toString() {
        return "[" + x + ", " + y + ", " + z + "]";
    }
}
