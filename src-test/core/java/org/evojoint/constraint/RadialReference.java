package org.evojoint.constraint;

import java.util.List;

import org.evojoint.quaternion.Vec3;

/**
 * An independent inside test for a loop that is star-shaped about a pole {@code p} (every half great circle
 * leaving {@code p} crosses the loop exactly once). The loop's crossing with the half-meridian through
 * {@code u} is found by intersecting great circles; {@code u} is inside the loop iff it is nearer to {@code p}
 * than that crossing. Shares nothing with the production parity test.
 */
final class RadialReference {

    private final Vec3 pole;
    private final List<Vec3> loop;

    RadialReference(Vec3 pole, List<Vec3> loop) {
        this.pole = pole.normalize();
        this.loop = loop;
    }

    /**
     * The signed angle (radians) by which {@code u} is inside the loop: its colatitude below the loop's at its
     * azimuth (positive: inside). {@code u} must not be the pole or its antipode.
     */
    double depthInside(Vec3 u) {
        Vec3 m = pole.cross(u).normalize(); // normal of u's meridian plane
        Vec3 w = u.minus(pole.times(u.dot(pole))).normalize(); // u's half-meridian leaves the pole along w
        double crossingColat = Double.NaN;
        int crossings = 0;
        for (int i = 0; i < loop.size(); i++) {
            Vec3 a = loop.get(i), b = loop.get((i + 1) % loop.size());
            double sa = m.dot(a), sb = m.dot(b);
            if ((sa > 0) == (sb > 0)) {
                continue; // the edge does not reach u's meridian plane
            }
            Vec3 x = a.cross(b).cross(m).normalize();
            if (x.dot(a.plus(b)) < 0) {
                x = x.negate(); // of the two intersections of the great circles, the one on the minor arc
            }
            if (x.dot(w) > 0) { // on u's half of the meridian
                crossings++;
                crossingColat = pole.angleTo(x);
            }
        }
        if (crossings != 1) {
            throw new IllegalStateException("the loop is not star-shaped about " + pole + " as seen from " + u
                    + ": " + crossings + " crossings");
        }
        return crossingColat - pole.angleTo(u);
    }
}
