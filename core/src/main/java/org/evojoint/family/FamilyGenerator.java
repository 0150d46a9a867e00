package org.evojoint.family;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.InvalidConstraintException;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * Draws a {@link Family} from a {@link FamilySpec}: the same spec and seed give the same joints on every machine
 * (every random number comes from {@link Rng} streams of the seed, and every angle goes through {@link StrictMath},
 * whose results are the same on every JVM).
 *
 * <p><b>Deal.</b> From stream {@code (seed, 0)}: which polygons are convex (exactly {@code round(share x count)}),
 * which joints are off centre (likewise, polygons and cones apart), and each joint's alignment (the listed
 * alignments in turn, then shuffled), so the shares are exact and their combinations random.
 *
 * <p><b>Polygons</b> (stream {@code (seed, 1, i)}), star-shaped about their centre {@code c}: a vertex count
 * uniform in the range; sorted azimuths about {@code c} at least {@code minGapDeg} apart (uniform gaps above the
 * minimum, a random rotation) with every gap below 180 degrees; and distances from {@code c}. Because a minor arc
 * sweeps less than 180 degrees of azimuth monotonically, each edge stays in its own azimuth wedge: the polygon is
 * simple and every meridian from {@code c} crosses it once. A convex polygon's vertices lie on an ellipse of the
 * gnomonic projection about {@code c} (which maps great circles to straight lines, so points in convex position
 * there are in convex position on the sphere), its semi-axes {@code tan} of two distances uniform in
 * {@code [boundaryDeg min, min(boundaryDeg max, 85)]}, rotated at random; a concave polygon's distances are
 * uniform in the whole range, and when none of them is reflex one vertex, chosen at random, is moved along its
 * meridian to a distance uniform between the range's minimum and the great circle through its neighbours. A draw is kept only when it passes every check, measured on the polygon as built:
 * {@link PolygonConstraint} accepts it; its whole boundary, edges included, lies within {@code boundaryDeg} of
 * {@code c} (the nearest boundary point of {@code c}, and of {@code -c} for the farthest); a convex draw turns
 * the same way at every vertex and a concave one has at least one reflex vertex (the sign of
 * {@code (v[i-1] x v[i]) . v[i+1]}). Otherwise it is drawn again, at most {@value #MAX_ATTEMPTS} times.
 *
 * <p><b>Limb and centre.</b> The limb's rest direction {@code a} is the dealt axis, or for {@code oblique} a
 * uniform random direction at least {@value #OBLIQUE_MARGIN_DEG} degrees from every coordinate axis (either
 * sign). The constraint is drawn about {@code a}; an off-centre joint's constraint is then turned rigidly about a
 * random axis perpendicular to {@code a} by {@code f d}, with {@code f} uniform in {@code offCenter} and {@code d}
 * the centre's distance to its nearest boundary point. Since {@code f < 1}, the rest direction stays inside, at
 * least {@code (1 - f) d} from the boundary: the rest pose is valid.
 *
 * <p><b>Cones</b> (stream {@code (seed, 2, j)}): radii evenly spaced over {@code coneRadiusDeg} (one cone: the
 * middle), centred or off centre as above.
 */
public final class FamilyGenerator {

    /** Draws per polygon before the generator gives up on the spec. */
    public static final int MAX_ATTEMPTS = 10_000;
    /** An oblique limb keeps at least this angle from every coordinate axis. */
    public static final double OBLIQUE_MARGIN_DEG = 15;
    /** A turn {@code (v[i-1] x v[i]) . v[i+1]} within this of 0 is neither convex nor reflex: such draws are redrawn. */
    static final double TURN_MARGIN = 1e-9;
    private static final double RANGE_SLACK_DEG = 1e-9;

    private FamilyGenerator() {
    }

    /**
     * The family of {@code spec}.
     *
     * @throws InvalidValueException if a polygon cannot be drawn within the spec's ranges in
     *                               {@value #MAX_ATTEMPTS} attempts
     */
    public static Family generate(FamilySpec spec) {
        Rng deal = Rng.stream(spec.seed(), 0);
        boolean[] convex = dealt(deal, spec.polygons(), spec.convexShare());
        boolean[] polygonOff = dealt(deal, spec.polygons(), spec.offCenterShare());
        FamilySpec.Alignment[] polygonAlign = dealtAlignments(deal, spec.polygons(), spec.alignments());
        boolean[] coneOff = dealt(deal, spec.cones(), spec.offCenterShare());
        FamilySpec.Alignment[] coneAlign = dealtAlignments(deal, spec.cones(), spec.alignments());
        int width = Math.max(2, Integer.toString(Math.max(spec.polygons(), spec.cones())).length());
        List<FamilyJoint> joints = new ArrayList<>(spec.size());
        for (int i = 0; i < spec.polygons(); i++) {
            joints.add(polygon(spec, i, convex[i], polygonAlign[i], polygonOff[i], width));
        }
        for (int j = 0; j < spec.cones(); j++) {
            joints.add(cone(spec, j, coneAlign[j], coneOff[j], width));
        }
        return new Family(spec, joints);
    }

    private static FamilyJoint polygon(FamilySpec spec, int i, boolean convex, FamilySpec.Alignment alignment,
                                       boolean off, int width) {
        Rng rng = Rng.stream(spec.seed(), 1, i);
        Vec3 a = axis(alignment, rng);
        int n = spec.minVertices() + rng.nextInt(spec.maxVertices() - spec.minVertices() + 1);
        double lo = spec.minBoundaryDeg();
        double hi = convex ? Math.min(spec.maxBoundaryDeg(), FamilySpec.CONVEX_LIMIT_DEG) : spec.maxBoundaryDeg();
        Vec3 e1 = perpendicular(a), e2 = a.cross(e1);
        for (int attempt = 0; attempt < MAX_ATTEMPTS; attempt++) {
            double[] azimuths = azimuths(n, Math.toRadians(spec.minGapDeg()), rng);
            if (azimuths == null) {
                continue;
            }
            double[] distances = convex ? ellipse(azimuths, lo, hi, rng) : uniform(n, lo, hi, rng);
            List<Vec3> vertices = new ArrayList<>(n);
            for (int k = 0; k < n; k++) {
                vertices.add(onSphere(a, e1, e2, azimuths[k], distances[k]));
            }
            if (!convex && turns(vertices)[1] == 0 && !indent(vertices, a, e1, e2, azimuths, lo, rng)) {
                continue;
            }
            PolygonConstraint p;
            try {
                p = PolygonConstraint.of(a, vertices);
            } catch (InvalidConstraintException e) {
                continue;
            }
            double nearest = Math.toDegrees(p.nearestBoundary(a).distance());
            double farthest = 180 - Math.toDegrees(p.nearestBoundary(a.negate()).distance());
            if (nearest < lo - RANGE_SLACK_DEG || farthest > hi + RANGE_SLACK_DEG) {
                continue;
            }
            int[] turns = turns(vertices);
            if (convex ? turns[1] > 0 || turns[2] > 0 : turns[1] == 0) {
                continue;
            }
            double offset = off ? offset(spec, nearest, rng) : 0;
            Vec3 c = a;
            if (off) {
                Vec3 w = perpendicularAt(e1, e2, rng);
                vertices = vertices.stream().map(v -> rotate(v, w, Math.toRadians(offset))).toList();
                c = rotate(a, w, Math.toRadians(offset));
            }
            ConstraintConfig.Polygon config = new ConstraintConfig.Polygon(c, vertices);
            String name = String.format(Locale.ROOT, "p%0" + width + "d-%s-%dv-%s%s", i + 1,
                    convex ? "convex" : "concave", n, alignment.label(), off ? "-off" : "");
            return joint(name, convex ? FamilyJoint.Shape.CONVEX : FamilyJoint.Shape.CONCAVE, alignment, a, config,
                    turns[1]);
        }
        throw new InvalidValueException("", String.format(Locale.ROOT, "polygon %d: no %s polygon of %d vertices at"
                + " least %s degrees apart with its boundary %s to %s degrees from its centre in %d draws; widen"
                + " boundaryDeg or lower minGapDeg", i + 1, convex ? "convex" : "concave", n,
                number(spec.minGapDeg()), number(lo), number(hi), MAX_ATTEMPTS));
    }

    private static FamilyJoint cone(FamilySpec spec, int j, FamilySpec.Alignment alignment, boolean off, int width) {
        Rng rng = Rng.stream(spec.seed(), 2, j);
        Vec3 a = axis(alignment, rng);
        double r = spec.cones() == 1 ? (spec.minConeDeg() + spec.maxConeDeg()) / 2
                : spec.minConeDeg() + (spec.maxConeDeg() - spec.minConeDeg()) * j / (spec.cones() - 1);
        Vec3 c = a;
        if (off) {
            double offset = offset(spec, r, rng);
            Vec3 e1 = perpendicular(a);
            c = rotate(a, perpendicularAt(e1, a.cross(e1), rng), Math.toRadians(offset));
        }
        String name = String.format(Locale.ROOT, "c%0" + width + "d-cone-%s-%s%s", j + 1, number(r),
                alignment.label(), off ? "-off" : "");
        return joint(name, FamilyJoint.Shape.CONE, alignment, a, new ConstraintConfig.Cone(c, r), 0);
    }

    /** The joint with its measurements taken on the constraint as built. */
    private static FamilyJoint joint(String name, FamilyJoint.Shape shape, FamilySpec.Alignment alignment, Vec3 a,
                                     ConstraintConfig config, int reflex) {
        Constraint built = config.build();
        Vec3 c = built.center();
        double nearest = Math.toDegrees(built.nearestBoundary(c).distance());
        double farthest = 180 - Math.toDegrees(built.nearestBoundary(c.negate()).distance());
        if (!built.contains(a)) {
            throw new IllegalStateException(name + ": the rest direction left the valid region");
        }
        double margin = Math.toDegrees(built.nearestBoundary(a).distance());
        return new FamilyJoint(name, shape, alignment, a, config, Math.toDegrees(a.angleTo(c)), nearest, farthest,
                reflex, margin);
    }

    private static double offset(FamilySpec spec, double distanceDeg, Rng rng) {
        double f = spec.maxOffCenter() == spec.minOffCenter() ? spec.minOffCenter()
                : rng.nextDouble(spec.minOffCenter(), spec.maxOffCenter());
        return f * distanceDeg;
    }

    /**
     * {@code n} sorted azimuths in [0, 2 pi) + a random rotation, neighbours (cyclically) at least {@code gap} apart:
     * uniform draws over the free angle {@code 2 pi - n gap}, sorted, with {@code k gap} added to the k-th. Null
     * when a gap reaches 180 degrees (an edge would then not stay in its wedge).
     */
    static double[] azimuths(int n, double gap, Rng rng) {
        double free = 2 * Math.PI - n * gap;
        double[] u = new double[n];
        for (int k = 0; k < n; k++) {
            u[k] = rng.nextDouble(0, free);
        }
        java.util.Arrays.sort(u);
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

    /** Distances of the points at {@code azimuths} on a random centred ellipse of the gnomonic projection. */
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

    /**
     * Makes a random vertex {@code k} reflex: moves it along its meridian to a distance uniform between {@code lo}
     * and where the meridian meets the great circle through its neighbours (inside that circle the turn at
     * {@code k} reverses). False when that circle passes nearer to the centre than {@code lo}.
     */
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

    /**
     * Counts of the vertices by turn: {@code [convex, reflex, flat]}, from the sign of
     * {@code (v[i-1] x v[i]) . v[i+1]} (positive: a left turn, convex for vertices counter-clockwise about the
     * centre).
     */
    static int[] turns(List<Vec3> v) {
        int n = v.size();
        int[] counts = new int[3];
        for (int i = 0; i < n; i++) {
            double t = v.get((i + n - 1) % n).cross(v.get(i)).dot(v.get((i + 1) % n));
            counts[t > TURN_MARGIN ? 0 : t < -TURN_MARGIN ? 1 : 2]++;
        }
        return counts;
    }

    /** The point at azimuth {@code phi} and distance {@code r} (radians) from {@code c} in the frame {@code e1, e2}. */
    private static Vec3 onSphere(Vec3 c, Vec3 e1, Vec3 e2, double phi, double r) {
        double sr = StrictMath.sin(r), cr = StrictMath.cos(r);
        double cp = StrictMath.cos(phi), sp = StrictMath.sin(phi);
        return c.times(cr).plus(e1.times(sr * cp)).plus(e2.times(sr * sp)).normalize();
    }

    /** {@code v} turned by {@code angle} about the unit axis {@code w} (Rodrigues). */
    static Vec3 rotate(Vec3 v, Vec3 w, double angle) {
        double c = StrictMath.cos(angle), s = StrictMath.sin(angle);
        return v.times(c).plus(w.cross(v).times(s)).plus(w.times(w.dot(v) * (1 - c))).normalize();
    }

    private static Vec3 perpendicular(Vec3 a) {
        return a.anyPerpendicular();
    }

    private static Vec3 perpendicularAt(Vec3 e1, Vec3 e2, Rng rng) {
        double psi = rng.nextDouble(0, 2 * Math.PI);
        return e1.times(StrictMath.cos(psi)).plus(e2.times(StrictMath.sin(psi))).normalize();
    }

    /** A coordinate axis, or a uniform random direction at least {@link #OBLIQUE_MARGIN_DEG} from all of them. */
    private static Vec3 axis(FamilySpec.Alignment alignment, Rng rng) {
        switch (alignment) {
            case X:
                return Vec3.X;
            case Y:
                return Vec3.Y;
            case Z:
                return Vec3.Z;
            default:
                double limit = StrictMath.cos(Math.toRadians(OBLIQUE_MARGIN_DEG));
                while (true) {
                    double z = rng.nextDouble(-1, 1), phi = rng.nextDouble(0, 2 * Math.PI);
                    double s = Math.sqrt(1 - z * z);
                    Vec3 v = new Vec3(s * StrictMath.cos(phi), s * StrictMath.sin(phi), z);
                    if (Math.abs(v.x()) < limit && Math.abs(v.y()) < limit && Math.abs(v.z()) < limit) {
                        return v.normalize();
                    }
                }
        }
    }

    /** {@code n} flags of which exactly {@code round(share n)} are set, in random order. */
    private static boolean[] dealt(Rng rng, int n, double share) {
        boolean[] out = new boolean[n];
        long k = Math.round(share * n);
        for (int i = 0; i < k; i++) {
            out[i] = true;
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            boolean t = out[i];
            out[i] = out[j];
            out[j] = t;
        }
        return out;
    }

    /** The alignments in turn, as many as {@code n}, in random order. */
    private static FamilySpec.Alignment[] dealtAlignments(Rng rng, int n, List<FamilySpec.Alignment> alignments) {
        FamilySpec.Alignment[] out = new FamilySpec.Alignment[n];
        for (int i = 0; i < n; i++) {
            out[i] = alignments.get(i % alignments.size());
        }
        for (int i = n - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            FamilySpec.Alignment t = out[i];
            out[i] = out[j];
            out[j] = t;
        }
        return out;
    }

    /** 10 or 42.5: an integral number of degrees without a fraction. */
    static String number(double deg) {
        return deg == Math.rint(deg) && Math.abs(deg) < 1e9 ? Long.toString((long) deg)
                : String.format(Locale.ROOT, "%.1f", deg);
    }
}
