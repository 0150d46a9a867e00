package org.evojoint.quaternion;

import java.util.SplittableRandom;

/**
 * Seeded sampling of directions and rotations for tests, on {@code java.util.SplittableRandom} so that the
 * geometry tests do not depend on the project's own generator (which has tests of its own).
 */
public final class Sampling {

    private Sampling() {
    }

    /** A direction uniform on the unit sphere. */
    public static Vec3 unitVector(SplittableRandom rnd) {
        double z = rnd.nextDouble(-1, 1), phi = rnd.nextDouble(0, 2 * Math.PI), r = Math.sqrt(1 - z * z);
        return new Vec3(r * Math.cos(phi), r * Math.sin(phi), z);
    }

    /** A rotation uniform in SO(3) (Shoemake's method). */
    public static Quaternion rotation(SplittableRandom rnd) {
        double u1 = rnd.nextDouble(), u2 = rnd.nextDouble(2 * Math.PI), u3 = rnd.nextDouble(2 * Math.PI);
        double a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
        return new Quaternion(a * Math.cos(u2), a * Math.sin(u2), b * Math.cos(u3), b * Math.sin(u3));
    }

    /** Two unit vectors perpendicular to the unit {@code pole} and to each other, built by Gram-Schmidt. */
    public static Vec3[] frame(Vec3 pole) {
        Vec3 seed = Math.abs(pole.x()) < 0.6 ? Vec3.X : Vec3.Z;
        Vec3 e1 = seed.minus(pole.times(seed.dot(pole))).normalize();
        Vec3 e2 = pole.cross(e1).normalize();
        return new Vec3[] {e1, e2};
    }

    /** The direction at {@code colatitude} from the unit {@code pole} and {@code azimuth} about it (radians). */
    public static Vec3 direction(Vec3 pole, double colatitude, double azimuth) {
        Vec3[] f = frame(pole);
        return pole.times(Math.cos(colatitude))
                .plus(f[0].times(Math.sin(colatitude) * Math.cos(azimuth)))
                .plus(f[1].times(Math.sin(colatitude) * Math.sin(azimuth)));
    }

    /** The direction at {@code angle} radians from the unit {@code from}, in a uniformly random direction. */
    public static Vec3 atAngle(Vec3 from, double angle, SplittableRandom rnd) {
        return direction(from, angle, rnd.nextDouble(2 * Math.PI));
    }

    /** Spherical interpolation between unit vectors {@code a} and {@code b} (not antipodal). */
    public static Vec3 slerp(Vec3 a, Vec3 b, double t) {
        double theta = a.angleTo(b);
        double s = Math.sin(theta);
        return a.times(Math.sin((1 - t) * theta) / s).plus(b.times(Math.sin(t * theta) / s));
    }
}
