package org.evojoint.quaternion;

/**
 * An immutable quaternion {@code (w, x, y, z)} with real part {@code w} (the paper's {@code s}).
 *
 * <p>Conventions, fixed throughout evojoint:
 * <ul>
 *   <li>Products are Hamilton products ({@code ij = k}).</li>
 *   <li>A unit quaternion {@code q} rotates a vector {@code v} as {@code q v q*} (active rotation, right-handed:
 *       a positive angle about {@code Z} takes {@code X} towards {@code Y}).</li>
 *   <li>{@code p.multiply(q)} is {@code p q}: apply {@code q} first, then {@code p}.</li>
 *   <li>{@code q} and {@code -q} are the same rotation; {@link #canonical()} picks {@code w >= 0}.</li>
 * </ul>
 * Operations that only make sense for unit quaternions (rotation, axis-angle) say so; they do not
 * re-normalise silently. Allocation-free variants for hot loops are in {@link QuaternionArrays}.
 */
public record Quaternion(double w, double x, double y, double z) {

    public static final Quaternion IDENTITY = new Quaternion(1, 0, 0, 0);

    public static Quaternion of(double w, double x, double y, double z) {
        return new Quaternion(w, x, y, z);
    }

    /** Reads {@code (w, x, y, z)} from {@code a[off..off+3]}. */
    public static Quaternion of(double[] a, int off) {
        return new Quaternion(a[off], a[off + 1], a[off + 2], a[off + 3]);
    }

    /**
     * The rotation by {@code angle} radians about {@code axis} (normalised here; it must be non-zero),
     * written with {@code w = cos(angle / 2)}.
     */
    public static Quaternion fromAxisAngle(Vec3 axis, double angle) {
        Vec3 n = axis.normalize();
        double s = Math.sin(angle / 2);
        return new Quaternion(Math.cos(angle / 2), n.x() * s, n.y() * s, n.z() * s);
    }

    /**
     * The minimal rotation taking direction {@code from} to direction {@code to} (neither need be unit, both
     * must be non-zero): axis {@code from x to}, angle {@code angle(from, to)}, so {@code w >= 0}. When the
     * directions are exactly opposite the axis is not defined by them; a deterministic perpendicular
     * ({@link Vec3#anyPerpendicular()} of {@code from}) is used.
     */
    public static Quaternion between(Vec3 from, Vec3 to) {
        double[] out = new double[4];
        QuaternionArrays.between(from.x(), from.y(), from.z(), to.x(), to.y(), to.z(), out, 0);
        return of(out, 0);
    }

    public Quaternion multiply(Quaternion q) {
        return new Quaternion(
                w * q.w - x * q.x - y * q.y - z * q.z,
                w * q.x + x * q.w + y * q.z - z * q.y,
                w * q.y - x * q.z + y * q.w + z * q.x,
                w * q.z + x * q.y - y * q.x + z * q.w);
    }

    public Quaternion conjugate() {
        return new Quaternion(w, -x, -y, -z);
    }

    public Quaternion negate() {
        return new Quaternion(-w, -x, -y, -z);
    }

    public Quaternion plus(Quaternion q) {
        return new Quaternion(w + q.w, x + q.x, y + q.y, z + q.z);
    }

    public Quaternion minus(Quaternion q) {
        return new Quaternion(w - q.w, x - q.x, y - q.y, z - q.z);
    }

    public Quaternion times(double s) {
        return new Quaternion(w * s, x * s, y * s, z * s);
    }

    /** The 4-D Euclidean inner product. */
    public double dot(Quaternion q) {
        return w * q.w + x * q.x + y * q.y + z * q.z;
    }

    public double norm() {
        return Math.sqrt(w * w + x * x + y * y + z * z);
    }

    public boolean isFinite() {
        return Double.isFinite(w) && Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    /** Whether {@code |norm - 1| <= eps}. */
    public boolean isUnit(double eps) {
        return Math.abs(norm() - 1) <= eps;
    }

    /**
     * This quaternion scaled to unit length; one already within 2 ulps of unit length is returned unchanged.
     *
     * @throws IllegalArgumentException for a zero or non-finite quaternion, which represents no rotation
     */
    public Quaternion normalize() {
        double n = norm();
        if ((n == 0 || n == Double.POSITIVE_INFINITY) && isFinite() && (w != 0 || x != 0 || y != 0 || z != 0)) {
            // the squared norm underflowed or overflowed: rescale by the largest component first
            double m = Math.max(Math.max(Math.abs(w), Math.abs(x)), Math.max(Math.abs(y), Math.abs(z)));
            return new Quaternion(w / m, x / m, y / m, z / m).normalize();
        }
        if (!(n > 0) || !Double.isFinite(n)) {
            throw new IllegalArgumentException("cannot normalise the quaternion " + this + ": its norm is " + n);
        }
        if (Math.abs(n - 1) <= 2 * Math.ulp(1.0)) {
            return this;
        }
        double inv = 1 / n; // as QuaternionArrays.normalizeInPlace, bit for bit
        return new Quaternion(w * inv, x * inv, y * inv, z * inv);
    }

    /** The inverse {@code q* / |q|^2}; for a unit quaternion this is the conjugate. */
    public Quaternion inverse() {
        double n2 = w * w + x * x + y * y + z * z;
        if (!(n2 > 0) || !Double.isFinite(n2)) {
            throw new IllegalArgumentException("the quaternion " + this + " has no inverse");
        }
        return new Quaternion(w / n2, -x / n2, -y / n2, -z / n2);
    }

    /** The vector {@code q v q*} ({@code q} must be unit). */
    public Vec3 rotate(Vec3 v) {
        double[] out = new double[3];
        QuaternionArrays.rotate(w, x, y, z, v.x(), v.y(), v.z(), out, 0);
        return new Vec3(out[0], out[1], out[2]);
    }

    /** The vector part {@code (x, y, z)}. */
    public Vec3 vector() {
        return new Vec3(x, y, z);
    }

    /**
     * The rotation angle in radians, in [0, pi], independent of the hemisphere ({@code q} and {@code -q} give
     * the same answer). This is the geodesic angle between this rotation and the identity.
     */
    public double rotationAngle() {
        return 2 * Math.atan2(Math.sqrt(x * x + y * y + z * z), Math.abs(w));
    }

    /**
     * The unit rotation axis, oriented so that the rotation angle is in [0, pi] (that is, the axis of
     * {@link #canonical()}); the identity has no axis and gets {@link Vec3#X}.
     */
    public Vec3 axis() {
        Quaternion c = canonical();
        double n = Math.sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
        return n > 0 ? new Vec3(c.x / n, c.y / n, c.z / n) : Vec3.X;
    }

    /**
     * The same rotation on the hemisphere {@code w >= 0}. When {@code w == 0} both signs qualify; the one whose
     * first non-zero component among {@code x, y, z} is positive is chosen, so the map is a function.
     */
    public Quaternion canonical() {
        if (w > 0) {
            return this;
        }
        if (w < 0) {
            return negate();
        }
        double first = x != 0 ? x : (y != 0 ? y : z);
        return first < 0 ? negate() : this;
    }

    /**
     * The geodesic angle in radians, in [0, pi], between the rotations {@code a} and {@code b} (unit):
     * {@code 2 acos |<a, b>|}, computed as {@code 4 atan2(|a - sb|, |a + sb|)} with {@code s = sign<a, b>},
     * which keeps full precision for nearly equal rotations.
     */
    public static double geodesicAngle(Quaternion a, Quaternion b) {
        return QuaternionArrays.geodesicAngle(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z);
    }

    public double angleTo(Quaternion b) {
        return geodesicAngle(this, b);
    }

    /**
     * Spherical linear interpolation along the shorter arc between the rotations {@code a} and {@code b}
     * (unit): {@code t = 0} gives {@code a}, {@code t = 1} gives {@code b} or {@code -b}, whichever is on
     * {@code a}'s side.
     */
    public static Quaternion slerp(Quaternion a, Quaternion b, double t) {
        Quaternion c = a.dot(b) < 0 ? b.negate() : b;
        double phi = 2 * Math.atan2(a.minus(c).norm(), a.plus(c).norm()); // 4-D angle between a and c
        if (phi < 1e-9) {
            return a.times(1 - t).plus(c.times(t)).normalize();
        }
        double s = Math.sin(phi);
        return a.times(Math.sin((1 - t) * phi) / s).plus(c.times(Math.sin(t * phi) / s));
    }

    /**
     * The swing-twist decomposition of this unit rotation about the unit {@code axis}: {@code q = swing twist}
     * with the twist about {@code axis} applied first. When the rotation turns {@code axis} by exactly pi the
     * twist is not determined; it is then the identity and the swing is {@code q}.
     */
    public SwingTwist swingTwist(Vec3 axis) {
        double p = x * axis.x() + y * axis.y() + z * axis.z();
        double tw = w, tx = p * axis.x(), ty = p * axis.y(), tz = p * axis.z();
        double n = Math.sqrt(tw * tw + tx * tx + ty * ty + tz * tz);
        Quaternion twist = n > 1e-300 ? new Quaternion(tw / n, tx / n, ty / n, tz / n) : IDENTITY;
        Quaternion swing = multiply(twist.conjugate());
        return new SwingTwist(swing, twist);
    }

    /** Component-wise comparison with tolerance {@code eps}; {@code q} and {@code -q} are different here. */
    public boolean equals(Quaternion q, double eps) {
        return Math.abs(w - q.w) <= eps && Math.abs(x - q.x) <= eps
                && Math.abs(y - q.y) <= eps && Math.abs(z - q.z) <= eps;
    }

    /** Whether the two unit quaternions are the same rotation within {@code eps} radians. */
    public boolean sameRotation(Quaternion q, double eps) {
        return geodesicAngle(this, q) <= eps;
    }

    /** Writes {@code (w, x, y, z)} into {@code a[off..off+3]}. */
    public void into(double[] a, int off) {
        a[off] = w;
        a[off + 1] = x;
        a[off + 2] = y;
        a[off + 3] = z;
    }

    public double[] toArray() {
        return new double[] {w, x, y, z};
    }

    @Override
    public String toString() {
        return "(" + w + ", " + x + ", " + y + ", " + z + ")";
    }
}
