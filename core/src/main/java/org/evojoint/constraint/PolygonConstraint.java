package org.evojoint.constraint;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * The "irregular" constraint: a simple spherical polygon, possibly concave, whose edges are minor
 * great-circle arcs between consecutive vertices (the last joined to the first). It divides the sphere into two
 * regions; the valid one is the region containing {@link #center()}.
 *
 * <p><b>Nearest boundary point.</b> For each edge {@code A B} with unit normal {@code n = A x B / |A x B|}, the
 * nearest point of its great circle to {@code u} is the normalised projection {@code p = u - (u.n) n}. If
 * {@code p} lies on the arc, it is the edge's candidate, at distance {@code atan2(|u.n|, |p|)}; otherwise the
 * nearer endpoint is (distance along a great circle grows monotonically away from the foot {@code p}). The
 * boundary point is the nearest candidate; it is unique unless a different candidate ties with it.
 *
 * <p><b>Inside test.</b> Crossing parity along a path from the centre to {@code u}: an even number of boundary
 * crossings keeps the centre's region. The path is the minor arc {@code c -> u}, or {@code c -> m -> u} through
 * one of a fixed set of auxiliary directions when the direct arc is ill-defined (u near the antipode of c) or
 * grazes a vertex; every decision is made with a clear margin from rounding. Directions within
 * {@link Constraint#BOUNDARY_TOLERANCE} of the boundary are on it, hence valid.
 */
public final class PolygonConstraint implements Constraint {

    /** Auxiliary path directions: fixed, irregular (so no symmetric polygon lines up with them). */
    private static final double[][] AUX = auxiliaryDirections(48);

    private final Vec3 center;
    private final List<Vec3> vertices;
    private final int n;
    // Per vertex i: the vertex, and for the edge i -> i+1 its unit normal and the two in-arc test normals.
    private final double[] vx, vy, vz;
    private final double[] nx, ny, nz;
    private final double[] ax, ay, az; // n x A: p is past A's end of the arc when p . (n x A) < 0
    private final double[] bx, by, bz; // B x n: p is past B's end when p . (B x n) < 0

    private PolygonConstraint(Vec3 center, List<Vec3> vertices) {
        this.center = center;
        this.vertices = List.copyOf(vertices);
        this.n = vertices.size();
        vx = new double[n];
        vy = new double[n];
        vz = new double[n];
        nx = new double[n];
        ny = new double[n];
        nz = new double[n];
        ax = new double[n];
        ay = new double[n];
        az = new double[n];
        bx = new double[n];
        by = new double[n];
        bz = new double[n];
        for (int i = 0; i < n; i++) {
            Vec3 a = vertices.get(i);
            vx[i] = a.x();
            vy[i] = a.y();
            vz[i] = a.z();
        }
        for (int i = 0; i < n; i++) {
            Vec3 a = vertices.get(i), b = vertices.get((i + 1) % n);
            Vec3 nn = a.cross(b).normalize();
            nx[i] = nn.x();
            ny[i] = nn.y();
            nz[i] = nn.z();
            Vec3 na = nn.cross(a), bn = b.cross(nn);
            ax[i] = na.x();
            ay[i] = na.y();
            az[i] = na.z();
            bx[i] = bn.x();
            by[i] = bn.y();
            bz[i] = bn.z();
        }
    }

    /**
     * A polygon with the given vertices (directions, normalised here) in boundary order and the centre that
     * picks the valid region.
     *
     * @throws InvalidConstraintException if there are fewer than 3 vertices, a vertex is not a direction,
     *                                    neighbours are identical or antipodal, edges intersect, touch or fold
     *                                    back, or the centre lies on the boundary
     */
    public static PolygonConstraint of(Vec3 center, List<Vec3> vertices) {
        if (vertices.size() < 3) {
            throw new InvalidConstraintException("a polygon needs at least 3 vertices, got " + vertices.size());
        }
        if (!center.isFinite() || center.norm() == 0) {
            throw new InvalidConstraintException("the polygon centre " + center + " is not a direction");
        }
        List<Vec3> unit = new ArrayList<>(vertices.size());
        for (int i = 0; i < vertices.size(); i++) {
            Vec3 v = vertices.get(i);
            if (v == null || !v.isFinite() || v.norm() == 0) {
                throw new InvalidConstraintException("polygon vertex " + i + " " + v + " is not a direction");
            }
            unit.add(v.normalize());
        }
        int n = unit.size();
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            double angle = unit.get(i).angleTo(unit.get(j));
            if (angle <= SAME_POINT_TOLERANCE) {
                throw new InvalidConstraintException("polygon vertices " + i + " and " + j + " are the same point");
            }
            if (angle >= Math.PI - 1e-9) {
                throw new InvalidConstraintException("polygon vertices " + i + " and " + j
                        + " are antipodal, so the edge between them is not defined");
            }
        }
        PolygonConstraint p = new PolygonConstraint(center.normalize(), unit);
        p.checkSimple();
        BoundaryQuery q = new BoundaryQuery();
        p.nearestBoundary(p.center.x(), p.center.y(), p.center.z(), q);
        if (q.distance <= BOUNDARY_TOLERANCE) {
            throw new InvalidConstraintException("the polygon centre " + p.center + " lies on the boundary");
        }
        return p;
    }

    @Override
    public String type() {
        return "polygon";
    }

    @Override
    public Vec3 center() {
        return center;
    }

    /** The unit vertices in boundary order. */
    public List<Vec3> vertices() {
        return vertices;
    }

    @Override
    public void nearestBoundary(double x, double y, double z, BoundaryQuery out) {
        // per edge: sin and cos of the candidate's distance, and the candidate point; distances are compared
        // through sin(d_i - d_j) = s_i c_j - c_i s_j, which is exact near ties, so only the winner needs atan2
        double[] cand = out.scratch(5 * n);
        int best = 0;
        for (int i = 0; i < n; i++) {
            int o = 5 * i;
            edgeNearest(i, x, y, z, cand, o);
            if (i > 0 && cand[o] * cand[5 * best + 1] - cand[o + 1] * cand[5 * best] < 0) {
                best = i;
            }
        }
        int b = 5 * best;
        double sb = cand[b], cb = cand[b + 1];
        double bx0 = cand[b + 2], by0 = cand[b + 3], bz0 = cand[b + 4];
        boolean unique = !Double.isNaN(bx0);
        for (int i = 0; i < n && unique; i++) {
            int o = 5 * i;
            if (i != best && cand[o] * cb - cand[o + 1] * sb <= TIE_TOLERANCE) {
                double ex = cand[o + 2] - bx0, ey = cand[o + 3] - by0, ez = cand[o + 4] - bz0;
                // chord length ~ angle for nearby points; NaN (an edge pole) counts as a distinct point
                unique = ex * ex + ey * ey + ez * ez <= SAME_POINT_TOLERANCE * SAME_POINT_TOLERANCE;
            }
        }
        if (Double.isNaN(bx0)) { // u is the pole of the nearest edge's circle: pick the edge's start
            bx0 = vx[best];
            by0 = vy[best];
            bz0 = vz[best];
        }
        out.set(bx0, by0, bz0, Math.atan2(sb, cb), unique);
    }

    /**
     * Writes the sine and cosine of the distance from {@code u} to edge {@code i}'s nearest point, and that point,
     * into {@code c[o..o+4]}.
     */
    private void edgeNearest(int i, double x, double y, double z, double[] c, int o) {
        double un = nx[i] * x + ny[i] * y + nz[i] * z;
        double px = x - un * nx[i], py = y - un * ny[i], pz = z - un * nz[i];
        double pn = Math.sqrt(px * px + py * py + pz * pz);
        if (pn <= TIE_TOLERANCE) { // u is a pole of the edge's great circle: the whole edge is equidistant
            c[o] = 1;
            c[o + 1] = 0;
            c[o + 2] = Double.NaN;
            c[o + 3] = Double.NaN;
            c[o + 4] = Double.NaN;
            return;
        }
        if (px * ax[i] + py * ay[i] + pz * az[i] >= 0 && px * bx[i] + py * by[i] + pz * bz[i] >= 0) {
            double inv = 1 / pn;
            c[o] = Math.abs(un); // |u| = 1: sin of the distance is |u.n|, its cosine |p|
            c[o + 1] = pn;
            c[o + 2] = px * inv;
            c[o + 3] = py * inv;
            c[o + 4] = pz * inv;
            return;
        }
        int j = i + 1 == n ? 0 : i + 1;
        double di = vx[i] * x + vy[i] * y + vz[i] * z, dj = vx[j] * x + vy[j] * y + vz[j] * z;
        int e = di >= dj ? i : j;
        double ex = vy[e] * z - vz[e] * y, ey = vz[e] * x - vx[e] * z, ez = vx[e] * y - vy[e] * x;
        c[o] = Math.sqrt(ex * ex + ey * ey + ez * ez);
        c[o + 1] = di >= dj ? di : dj;
        c[o + 2] = vx[e];
        c[o + 3] = vy[e];
        c[o + 4] = vz[e];
    }

    @Override
    public boolean contains(double x, double y, double z) {
        BoundaryQuery q = new BoundaryQuery();
        nearestBoundary(x, y, z, q);
        return contains(x, y, z, q);
    }

    @Override
    public boolean contains(double x, double y, double z, BoundaryQuery near) {
        if (near.distance <= BOUNDARY_TOLERANCE) {
            return true;
        }
        return insideStrictly(x, y, z);
    }

    /** Parity test for a direction known to be clear of the boundary. */
    private boolean insideStrictly(double x, double y, double z) {
        double cx = center.x(), cy = center.y(), cz = center.z();
        int direct = crossings(cx, cy, cz, x, y, z);
        if (direct >= 0) {
            return (direct & 1) == 0;
        }
        for (double[] m : AUX) {
            int first = crossings(cx, cy, cz, m[0], m[1], m[2]);
            if (first < 0) {
                continue;
            }
            int second = crossings(m[0], m[1], m[2], x, y, z);
            if (second >= 0) {
                return ((first + second) & 1) == 0;
            }
        }
        throw new IllegalStateException("no clear path from the centre to " + new Vec3(x, y, z));
    }

    /**
     * The number of boundary crossings of the minor arc {@code P -> Q}, or -1 when that arc is not usable
     * (nearly antipodal endpoints, or a degenerate crossing).
     */
    private int crossings(double px, double py, double pz, double qx, double qy, double qz) {
        double dot = px * qx + py * qy + pz * qz;
        if (dot < -0.5) {
            return -1;
        }
        double kx = py * qz - pz * qy, ky = pz * qx - px * qz, kz = px * qy - py * qx;
        double kn = Math.sqrt(kx * kx + ky * ky + kz * kz);
        if (kn < SphericalArcs.DEGENERATE) {
            return 0; // P and Q coincide; neither is on the boundary, so nothing lies between them
        }
        kx /= kn;
        ky /= kn;
        kz /= kn;
        int count = 0;
        for (int i = 0; i < n; i++) {
            int j = i + 1 == n ? 0 : i + 1;
            SphericalArcs.Crossing c = SphericalArcs.crossing(px, py, pz, qx, qy, qz, kx, ky, kz,
                    vx[i], vy[i], vz[i], vx[j], vy[j], vz[j], nx[i], ny[i], nz[i]);
            if (c == SphericalArcs.Crossing.DEGENERATE) {
                return -1;
            }
            if (c == SphericalArcs.Crossing.CROSS) {
                count++;
            }
        }
        return count;
    }

    /** Refuses self-intersecting, touching and folded-back boundaries. */
    private void checkSimple() {
        BoundaryQuery q = new BoundaryQuery();
        for (int i = 0; i < n; i++) {
            int i1 = (i + 1) % n;
            for (int j = i + 1; j < n; j++) {
                int j1 = (j + 1) % n;
                boolean adjacent = i1 == j || j1 == i;
                if (adjacent) {
                    // sharing a vertex: they overlap only if one folds back along the other's great circle
                    int shared = i1 == j ? i1 : i;
                    int otherOfI = shared == i1 ? i : i1;
                    int otherOfJ = shared == j ? j1 : j;
                    if (distanceToEdge(j, vx[otherOfI], vy[otherOfI], vz[otherOfI], q) <= BOUNDARY_TOLERANCE
                            || distanceToEdge(i, vx[otherOfJ], vy[otherOfJ], vz[otherOfJ], q) <= BOUNDARY_TOLERANCE) {
                        throw new InvalidConstraintException("polygon edges " + i + "-" + i1 + " and " + j + "-" + j1
                                + " fold back on each other");
                    }
                    continue;
                }
                if (distanceToEdge(j, vx[i], vy[i], vz[i], q) <= BOUNDARY_TOLERANCE
                        || distanceToEdge(j, vx[i1], vy[i1], vz[i1], q) <= BOUNDARY_TOLERANCE
                        || distanceToEdge(i, vx[j], vy[j], vz[j], q) <= BOUNDARY_TOLERANCE
                        || distanceToEdge(i, vx[j1], vy[j1], vz[j1], q) <= BOUNDARY_TOLERANCE) {
                    throw new InvalidConstraintException("polygon edges " + i + "-" + i1 + " and " + j + "-" + j1
                            + " touch: the polygon is not simple");
                }
                double kx = nx[i], ky = ny[i], kz = nz[i];
                SphericalArcs.Crossing c = SphericalArcs.crossing(vx[i], vy[i], vz[i], vx[i1], vy[i1], vz[i1],
                        kx, ky, kz, vx[j], vy[j], vz[j], vx[j1], vy[j1], vz[j1], nx[j], ny[j], nz[j]);
                // DEGENERATE here is no crossing: no endpoint of either edge is on the other (checked above), so
                // the edges lie on one great circle without overlapping (e.g. the two arm tops of a U), or a vertex
                // of one lies on the other's great circle away from its arc
                if (c == SphericalArcs.Crossing.CROSS) {
                    throw new InvalidConstraintException("polygon edges " + i + "-" + i1 + " and " + j + "-" + j1
                            + " cross: the polygon is not simple");
                }
            }
        }
    }

    private double distanceToEdge(int edge, double x, double y, double z, BoundaryQuery q) {
        double[] c = q.scratch(5);
        edgeNearest(edge, x, y, z, c, 0);
        return Math.atan2(c[0], c[1]);
    }

    private static double[][] auxiliaryDirections(int count) {
        Rng rng = Rng.seeded(0x5EED_A11CEL);
        double[][] dirs = new double[count][];
        for (int i = 0; i < count; i++) {
            double z = rng.nextDouble(-1, 1), phi = rng.nextDouble(0, 2 * Math.PI), r = Math.sqrt(1 - z * z);
            dirs[i] = new double[] {r * Math.cos(phi), r * Math.sin(phi), z};
        }
        return dirs;
    }

    @Override
    public String toString() {
        return "polygon(center " + center + ", " + n + " vertices)";
    }
}
