package org.evojoint.constraint;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;

/**
 * Hand-made polygons for the constraint tests. Plane figures are lifted to the sphere with the gnomonic map
 * about +Y, {@code (a, b) -> (a, 1, b) / |(a, 1, b)|}, which takes straight segments to great-circle arcs; so a
 * point is inside the spherical polygon exactly when its plane preimage is inside the plane polygon.
 */
final class Shapes {

    private Shapes() {
    }

    /** The gnomonic image about +Y of the plane point (a, b). */
    static Vec3 g(double a, double b) {
        return new Vec3(a, 1, b).normalize();
    }

    static List<Vec3> gnomonic(double... ab) {
        List<Vec3> out = new ArrayList<>();
        for (int i = 0; i < ab.length; i += 2) {
            out.add(g(ab[i], ab[i + 1]));
        }
        return out;
    }

    /**
     * An L about +Y: the corner square [-0.25, 0.25]^2 holds the centre, one arm runs along +a to 0.75, the other
     * along +b to 0.75, and the notch is the square [0.25, 0.75]^2.
     */
    static List<Vec3> lShape() {
        return gnomonic(-0.25, -0.25, 0.75, -0.25, 0.75, 0.25, 0.25, 0.25, 0.25, 0.75, -0.25, 0.75);
    }

    /** A five-pointed star about +Y: tips at radius 0.6 (plane angles 90 + 72k degrees), notches at 0.25. */
    static List<Vec3> fivePointStar() {
        List<Vec3> out = new ArrayList<>();
        for (int k = 0; k < 10; k++) {
            double r = k % 2 == 0 ? 0.6 : 0.25, phi = Math.toRadians(90 + 36 * k);
            out.add(g(r * Math.cos(phi), r * Math.sin(phi)));
        }
        return out;
    }

    /** The plane point at radius r and plane angle (degrees) of the star's picture. */
    static Vec3 starPoint(double r, double angleDeg) {
        double phi = Math.toRadians(angleDeg);
        return g(r * Math.cos(phi), r * Math.sin(phi));
    }

    /**
     * A U about +Y: two arms rising to b = 2 from a base on b = -1; the tops of both arms lie on the line b = 2,
     * so two non-adjacent edges share a great circle. The centre g(0, -0.5) is in the base.
     */
    static List<Vec3> uShape() {
        return gnomonic(-1.5, -1, 1.5, -1, 1.5, 2, 0.5, 2, 0.5, 0, -0.5, 0, -0.5, 2, -1.5, 2);
    }

    /** A square about +Y with corners (+-1, +-1): symmetric under swapping a and b. */
    static List<Vec3> square() {
        return gnomonic(-1, -1, 1, -1, 1, 1, -1, 1);
    }

    /** Colatitudes (degrees) and azimuths (degrees) of the irregular concave star: boundary 40 to 100 deg out. */
    static final double[] STAR_COLATITUDES = {100, 45, 88, 40, 96, 52, 100, 43, 75, 48};
    static final double[] STAR_AZIMUTHS = {0, 31, 68, 110, 148, 187, 221, 259, 300, 333};

    /** The irregular concave 10-vertex star about {@code pole}, vertices 40 to 100 degrees from it. */
    static List<Vec3> irregularStar(Vec3 pole) {
        return radial(pole, STAR_COLATITUDES, STAR_AZIMUTHS);
    }

    /** Eight vertices 100 degrees from {@code pole} at irregular azimuths: the region about the pole is the big side. */
    static List<Vec3> beyondHemisphere(Vec3 pole) {
        double[] colat = {100, 100, 100, 100, 100, 100, 100, 100};
        return radial(pole, colat, new double[] {0, 40, 95, 130, 180, 230, 275, 320});
    }

    /** A small irregular hexagon 25 degrees around {@code pole}. */
    static List<Vec3> smallLoop(Vec3 pole) {
        return radial(pole, new double[] {25, 22, 27, 25, 20, 26}, new double[] {0, 55, 120, 185, 240, 300});
    }

    static List<Vec3> radial(Vec3 pole, double[] colatDeg, double[] azDeg) {
        List<Vec3> out = new ArrayList<>();
        for (int i = 0; i < colatDeg.length; i++) {
            out.add(Sampling.direction(pole, Math.toRadians(colatDeg[i]), Math.toRadians(azDeg[i])));
        }
        return out;
    }

    static List<Vec3> rotated(Quaternion r, List<Vec3> vs) {
        return vs.stream().map(r::rotate).toList();
    }

    static List<Vec3> reversed(List<Vec3> vs) {
        List<Vec3> out = new ArrayList<>(vs);
        java.util.Collections.reverse(out);
        return out;
    }

    /** A fixed, unremarkable rotation to move shapes off the coordinate axes. */
    static final Quaternion TILT = Quaternion.fromAxisAngle(new Vec3(0.3, -0.5, 0.8), 1.234);

    /** An arbitrary pole (not a coordinate axis). */
    static final Vec3 OBLIQUE = new Vec3(0.48, -0.6, 0.64).normalize();
}
