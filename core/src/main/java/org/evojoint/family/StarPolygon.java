package org.evojoint.family;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.evojoint.constraint.InvalidConstraintException;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * One draw of a family polygon, star-shaped about its centre {@code c}.
 *
 * <p><b>Azimuths</b> about {@code c}: uniform draws over the free angle {@code 360 - n minGap}, sorted, the k-th
 * plus {@code k minGap}, turned by a random angle; a draw with a gap of 180 degrees or more fails. Because a minor
 * arc sweeps less than 180 degrees of azimuth, monotonically, each edge stays in its own wedge between its
 * vertices' azimuths: the polygon is simple and every meridian from {@code c} crosses it once.
 *
 * <p><b>Distances</b> from {@code c}. Convex: the points at those azimuths on an ellipse of the gnomonic projection
 * about {@code c} (which maps great circles to straight lines, so points in convex position there are in convex
 * position on the sphere), its semi-axes {@code tan} of two distances uniform in {@code [lo, hi]}, at a random
 * tilt. Concave: uniform in {@code [lo, hi]}, and when no vertex is reflex, one vertex chosen at random is moved
 * along its meridian to a distance uniform between {@code lo} and the great circle through its neighbours.
 *
 * <p><b>Checks</b>, measured on the polygon as built: {@link PolygonConstraint} accepts it; its whole boundary,
 * edges included, lies within {@code [lo, hi]} of {@code c} (the nearest boundary point of {@code c}, and of
 * {@code -c} for the farthest); a convex draw turns the same way at every vertex and a concave one has at least
 * one reflex vertex, by the sign of {@code (v[i-1] x v[i]) . v[i+1]}. A draw that fails one is null.
 */
final class StarPolygon {

    /** A turn {@code (v[i-1] x v[i]) . v[i+1]} within this of 0 is neither convex nor reflex: such draws fail. */
    static final double TURN_MARGIN = 1e-9;
    private static final double RANGE_SLACK_DEG = 1e-9;

    /** A polygon that passed every check: its vertices, its centre's distance to the boundary, its reflex vertices. */
    record Drawn(List<Vec3> vertices, double nearestDeg, int reflex) {
    }

    private StarPolygon() {
    }

    /**
     * One draw of {@code n} vertices about {@code c} (with {@code e1, e2} completing a right-handed frame), the
     * boundary within {@code [lo, hi]} degrees of {@code c}, neighbours' azimuths at least {@code gap} radians
     * apart; null when the draw fails a check.
     */
    static Drawn draw(Vec3 c, Vec3 e1, Vec3 e2, int n, boolean convex, double lo, double hi, double gap, Rng rng) {
        double[] azimuths = azimuths(n, gap, rng);
        if (azimuths == null) {
            return null;
        }
        double[] distances = convex ? ellipse(azimuths, lo, hi, rng) : uniform(n, lo, hi, rng);
        List<Vec3> vertices = new ArrayList<>(n);
        for (int k = 0; k < n; k++) {
            vertices.add(onSphere(c, e1, e2, azimuths[k], distances[k]));
        }
        if (!convex && turns(vertices)[1] == 0 && !indent(vertices, c, e1, e2, azimuths, lo, rng)) {
            return null;
        }
        PolygonConstraint p;
        try {
            p = PolygonConstraint.of(c, vertices);
        } catch (InvalidConstraintException e) {
            return null;
        }
        double nearest = Math.toDegrees(p.nearestBoundary(c).distance());
        double farthest = 180 - Math.toDegrees(p.nearestBoundary(c.negate()).distance());
        if (nearest < lo - RANGE_SLACK_DEG || farthest > hi + RANGE_SLACK_DEG) {
            return null;
        }
        int[] turns = turns(vertices);
        if (convex ? turns[1] > 0 || turns[2] > 0 : turns[1] == 0) {
            return null;
        }
        return new Drawn(List.copyOf(vertices), nearest, turns[1]);
    }

    static double[] azimuths(int n, double gap, Rng rng) {
        double free = 2 * Math.PI - n * gap;
        double[] u = new double[n];
        for (int k = 0; k < n; k++) {
            u[k] = rng.nextDouble(0, free);
        }
        Arrays.sort(u);
        double start = rng.nextDouble(0, 2 * Math.PI);
        double[] az = new double[n];
        for (int k = 0; k < n; k++) {
            az[k] = start + u[k] + k * gap;
        }
        for (int k = 0; k < n; k++) {
            double g = k + 1 < n ? az[k + 1] - az[k] : az[0] + 2 * Math.PI - az[k];
            if (g >= Math.PI - 1e-6) {
                return null;
            }
        }
        return az;
    }

    private static double[] ellipse(double[] azimuths, double lo, double hi, Rng rng) {
        double sa = StrictMath.tan(Math.toRadians(rng.nextDouble(lo, hi)));
        double sb = StrictMath.tan(Math.toRadians(rng.nextDouble(lo, hi)));
        double tilt = rng.nextDouble(0, Math.PI);
        double[] d = new double[azimuths.length];
        for (int k = 0; k < d.length; k++) {
            double t = azimuths[k] - tilt;
            double ct = StrictMath.cos(t), st = StrictMath.sin(t);
            double rho = sa * sb / Math.sqrt(sb * sb * ct * ct + sa * sa * st * st);
            d[k] = StrictMath.atan(rho);
        }
        return d;
    }

    private static boolean indent(List<Vec3> vertices, Vec3 c, Vec3 e1, Vec3 e2, double[] azimuths, double lo,
                                  Rng rng) {
        int n = vertices.size();
        int k = rng.nextInt(n);
        Vec3 chord = vertices.get((k + n - 1) % n).cross(vertices.get((k + 1) % n));
        double cp = StrictMath.cos(azimuths[k]), sp = StrictMath.sin(azimuths[k]);
        Vec3 d = e1.times(cp).plus(e2.times(sp));
        Vec3 meridian = e2.times(cp).minus(e1.times(sp));
        Vec3 x = chord.cross(meridian);
        if (x.dot(d) < 0) {
            x = x.negate();
        }
        double limit = StrictMath.atan2(x.dot(d), x.dot(c));
        double low = Math.toRadians(lo);
        if (!(limit > low)) {
            return false;
        }
        vertices.set(k, onSphere(c, e1, e2, azimuths[k], rng.nextDouble(low, limit)));
        return true;
    }

    private static double[] uniform(int n, double lo, double hi, Rng rng) {
        double[] d = new double[n];
        for (int k = 0; k < n; k++) {
            d[k] = Math.toRadians(rng.nextDouble(lo, hi));
        }
        return d;
    }

    static int[] turns(List<Vec3> v) {
        int n = v.size();
        int[] counts = new int[3];
        for (int i = 0; i < n; i++) {
            double t = v.get((i + n - 1) % n).cross(v.get(i)).dot(v.get((i + 1) % n));
            counts[t > TURN_MARGIN ? 0 : t < -TURN_MARGIN ? 1 : 2]++;
        }
        return counts;
    }

    private static Vec3 onSphere(Vec3 c, Vec3 e1, Vec3 e2, double phi, double r) {
        double sr = StrictMath.sin(r), cr = StrictMath.cos(r);
        double cp = StrictMath.cos(phi), sp = StrictMath.sin(phi);
        return c.times(cr).plus(e1.times(sr * cp)).plus(e2.times(sr * sp)).normalize();
    }
}
