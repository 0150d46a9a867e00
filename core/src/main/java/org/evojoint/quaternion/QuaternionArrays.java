package org.evojoint.quaternion;

/**
 * Allocation-free quaternion operations for hot paths, on scalars and on {@code double[]} slices. The
 * conventions are those of {@link Quaternion}. Output arrays are "modified"; inputs are "not modified". Output
 * slices may alias inputs only where a method says so.
 */
public final class QuaternionArrays {

    private QuaternionArrays() {
    }

    /** {@code out = a b} (Hamilton). {@code out} may alias {@code a} or {@code b}. */
    public static void multiply(double[] a, int ao, double[] b, int bo, double[] out, int oo) {
        multiply(a[ao], a[ao + 1], a[ao + 2], a[ao + 3], b[bo], b[bo + 1], b[bo + 2], b[bo + 3], out, oo);
    }

    /** {@code out = (aw, ax, ay, az)(bw, bx, by, bz)} (Hamilton). */
    public static void multiply(double aw, double ax, double ay, double az,
                                double bw, double bx, double by, double bz, double[] out, int oo) {
        out[oo] = aw * bw - ax * bx - ay * by - az * bz;
        out[oo + 1] = aw * bx + ax * bw + ay * bz - az * by;
        out[oo + 2] = aw * by - ax * bz + ay * bw + az * bx;
        out[oo + 3] = aw * bz + ax * by - ay * bx + az * bw;
    }

    /**
     * {@code out = q v q*} for the unit quaternion {@code (w, x, y, z)}, via {@code t = 2 (qv x v)},
     * {@code v' = v + w t + qv x t} (15 multiplications instead of the 32 of two full products).
     */
    public static void rotate(double w, double x, double y, double z,
                              double vx, double vy, double vz, double[] out, int oo) {
        double tx = 2 * (y * vz - z * vy);
        double ty = 2 * (z * vx - x * vz);
        double tz = 2 * (x * vy - y * vx);
        out[oo] = vx + w * tx + (y * tz - z * ty);
        out[oo + 1] = vy + w * ty + (z * tx - x * tz);
        out[oo + 2] = vz + w * tz + (x * ty - y * tx);
    }

    /**
     * Scales {@code q[off..off+3]} to unit length in place and returns the norm it had. A zero or non-finite
     * quaternion is left unchanged and {@code 0} or {@code NaN} returned; callers decide what that means.
     */
    public static double normalizeInPlace(double[] q, int off) {
        double n = Math.sqrt(q[off] * q[off] + q[off + 1] * q[off + 1] + q[off + 2] * q[off + 2]
                + q[off + 3] * q[off + 3]);
        if (n > 0 && Double.isFinite(n)) {
            double inv = 1 / n; // one division instead of four; the result is unit to an ulp either way
            q[off] *= inv;
            q[off + 1] *= inv;
            q[off + 2] *= inv;
            q[off + 3] *= inv;
        }
        return n;
    }

    /**
     * The Euclidean norm of {@code (w, x, y, z)} without overflow or underflow in the squares: the components
     * are scaled by a power of two (exactly) near the largest one first. {@code (1e200, 1e200, 0, 0)} has norm
     * 1.414e200 and {@code (1e-300, 0, 0, 0)} has 1e-300, where the plain formula says infinity and zero.
     */
    public static double scaledNorm(double w, double x, double y, double z) {
        double m = Math.max(Math.max(Math.abs(w), Math.abs(x)), Math.max(Math.abs(y), Math.abs(z)));
        if (m == 0 || !Double.isFinite(m)) {
            return m == 0 ? 0 : Math.sqrt(w * w + x * x + y * y + z * z); // NaN or infinity as it is
        }
        int e = Math.getExponent(m);
        double sw = Math.scalb(w, -e), sx = Math.scalb(x, -e), sy = Math.scalb(y, -e), sz = Math.scalb(z, -e);
        return Math.scalb(Math.sqrt(sw * sw + sx * sx + sy * sy + sz * sz), e);
    }

    /** The geodesic angle between two unit rotations; see {@link Quaternion#geodesicAngle}. */
    public static double geodesicAngle(double aw, double ax, double ay, double az,
                                       double bw, double bx, double by, double bz) {
        double s = aw * bw + ax * bx + ay * by + az * bz >= 0 ? 1 : -1;
        double dw = aw - s * bw, dx = ax - s * bx, dy = ay - s * by, dz = az - s * bz;
        double pw = aw + s * bw, px = ax + s * bx, py = ay + s * by, pz = az + s * bz;
        // for rotations a half-turn apart (<a, b> ~ 0) rounding can make |a - sb| exceed |a + sb|, which would
        // give pi plus an ulp; the true angle never exceeds pi
        return Math.min(Math.PI, 4 * Math.atan2(Math.sqrt(dw * dw + dx * dx + dy * dy + dz * dz),
                Math.sqrt(pw * pw + px * px + py * py + pz * pz)));
    }

    /**
     * Writes into {@code out[oo..oo+3]} the minimal rotation taking direction {@code f} to direction {@code t}
     * (both non-zero, not necessarily unit), with {@code w >= 0}; see {@link Quaternion#between}.
     */
    public static void between(double fx, double fy, double fz, double tx, double ty, double tz,
                               double[] out, int oo) {
        double cx = fy * tz - fz * ty, cy = fz * tx - fx * tz, cz = fx * ty - fy * tx;
        double c = Math.sqrt(cx * cx + cy * cy + cz * cz);
        double d = fx * tx + fy * ty + fz * tz;
        if (!(c > 0) && !(d < 0)) { // parallel (or a zero vector, refused by the callers)
            out[oo] = 1;
            out[oo + 1] = 0;
            out[oo + 2] = 0;
            out[oo + 3] = 0;
            return;
        }
        if (!(c > 0)) { // exactly opposite: any perpendicular axis is minimal; pick a deterministic one
            Vec3 p = new Vec3(fx, fy, fz).anyPerpendicular();
            out[oo] = 0;
            out[oo + 1] = p.x();
            out[oo + 2] = p.y();
            out[oo + 3] = p.z();
            return;
        }
        double half = 0.5 * Math.atan2(c, d);
        double s = Math.sin(half) / c;
        out[oo] = Math.cos(half);
        out[oo + 1] = cx * s;
        out[oo + 2] = cy * s;
        out[oo + 3] = cz * s;
    }
}
