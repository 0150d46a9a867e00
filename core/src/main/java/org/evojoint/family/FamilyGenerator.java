package org.evojoint.family;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Constraint;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * Draws a {@link Family} from a {@link FamilySpec}: the same spec and seed give the same joints on every machine.
 * Every random number comes from {@link Rng} streams of the seed and every angle of the construction goes through
 * {@link StrictMath}, whose results are the same on every JVM; the checks that accept a draw compare exact geometry
 * against margins far above rounding.
 *
 * <p><b>Deal.</b> From stream {@code (seed, 0)}: which polygons are convex (exactly {@code round(share x count)}),
 * which joints are off centre (likewise, polygons and cones apart), and each joint's alignment (the listed
 * alignments in turn, then shuffled), so the shares are exact and their combinations random.
 *
 * <p><b>Polygons</b> (stream {@code (seed, 1, i)}): a vertex count uniform in the range, then star-shaped
 * polygons about the limb's rest direction drawn by {@link StarPolygon#draw} until one passes its checks, at most
 * {@value #MAX_ATTEMPTS} times; a convex one's boundary within {@code [boundaryDeg min, min(boundaryDeg max, 85)]}
 * (a convex polygon lies within a hemisphere), a concave one's within {@code boundaryDeg}.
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
        Vec3 e1 = a.anyPerpendicular(), e2 = a.cross(e1);
        for (int attempt = 0; attempt < MAX_ATTEMPTS; attempt++) {
            StarPolygon.Drawn d = StarPolygon.draw(a, e1, e2, n, convex, lo, hi, Math.toRadians(spec.minGapDeg()),
                    rng);
            if (d == null) {
                continue;
            }
            List<Vec3> vertices = d.vertices();
            double nearest = d.nearestDeg();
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
                    d.reflex());
        }
        throw new InvalidValueException("", String.format(Locale.ROOT, "polygon %d: no %s polygon of %d vertices at"
                + " least %s degrees apart with its boundary %s to %s degrees from its centre in %d draws; widen"
                + " boundaryDeg or lower minGapDeg", i + 1, convex ? "convex" : "concave", n,
                plain(spec.minGapDeg()), plain(lo), plain(hi), MAX_ATTEMPTS));
    }

    private static FamilyJoint cone(FamilySpec spec, int j, FamilySpec.Alignment alignment, boolean off, int width) {
        Rng rng = Rng.stream(spec.seed(), 2, j);
        Vec3 a = axis(alignment, rng);
        double r = spec.cones() == 1 ? (spec.minConeDeg() + spec.maxConeDeg()) / 2
                : spec.minConeDeg() + (spec.maxConeDeg() - spec.minConeDeg()) * j / (spec.cones() - 1);
        Vec3 c = a;
        if (off) {
            double offset = offset(spec, r, rng);
            Vec3 e1 = a.anyPerpendicular();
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
    /** Distances of the points at {@code azimuths} on a random centred ellipse of the gnomonic projection. */
    /**
     * Makes a random vertex {@code k} reflex: moves it along its meridian to a distance uniform between {@code lo}
     * and where the meridian meets the great circle through its neighbours (inside that circle the turn at
     * {@code k} reverses). False when that circle passes nearer to the centre than {@code lo}.
     */
    /**
     * Counts of the vertices by turn: {@code [convex, reflex, flat]}, from the sign of
     * {@code (v[i-1] x v[i]) . v[i+1]} (positive: a left turn, convex for vertices counter-clockwise about the
     * centre).
     */
    /** The point at azimuth {@code phi} and distance {@code r} (radians) from {@code c} in the frame {@code e1, e2}. */
    /** {@code v} turned by {@code angle} about the unit axis {@code w} (Rodrigues). */
    static Vec3 rotate(Vec3 v, Vec3 w, double angle) {
        double c = StrictMath.cos(angle), s = StrictMath.sin(angle);
        return v.times(c).plus(w.cross(v).times(s)).plus(w.times(w.dot(v) * (1 - c))).normalize();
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

    /** 10 or 20.01: a number as written, without a trailing {@code .0}. */
    private static String plain(double v) {
        return java.math.BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
    }

    /** 10 or 42.5: an integral number of degrees without a fraction, any other to one decimal (for names). */
    static String number(double deg) {
        return deg == Math.rint(deg) && Math.abs(deg) < 1e9 ? Long.toString((long) deg)
                : String.format(Locale.ROOT, "%.1f", deg);
    }
}
