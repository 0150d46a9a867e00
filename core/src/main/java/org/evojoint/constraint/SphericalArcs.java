package org.evojoint.constraint;

/**
 * Primitive predicates on minor great-circle arcs, shared by polygon validation and the inside test. Vectors
 * are passed as components to keep the callers allocation-free.
 */
final class SphericalArcs {

    /** Orientation values whose magnitude is below this are treated as "on the great circle". */
    static final double DEGENERATE = 1e-12;

    private SphericalArcs() {
    }

    /** Result of {@link #crossing}. */
    enum Crossing { NONE, CROSS, DEGENERATE }

    /**
     * Whether the minor arc {@code P -> Q} crosses the minor arc {@code A -> B} at a single interior point.
     * {@code n} is the unit normal of {@code A x B} and {@code k} the unit normal of {@code P x Q}. Following the
     * sign rule of S2's {@code CrossingSign}: the arcs cross iff
     * {@code -O(A,B,P) = O(A,B,Q) = -O(P,Q,B) = O(P,Q,A)}, where {@code O(a,b,c) = sign((a x b) . c)}; the last
     * equalities separate the real intersection from its antipode. An endpoint of {@code P -> Q} that lies on
     * the great circle of {@code A B} (but, the callers guarantee, off the arc) meets that circle at the endpoint
     * only, so it is no crossing. When the decision would hinge on a sign within {@link #DEGENERATE} of zero
     * the answer is {@code DEGENERATE} and the caller must take another path.
     */
    static Crossing crossing(double px, double py, double pz, double qx, double qy, double qz,
                             double kx, double ky, double kz,
                             double ax, double ay, double az, double bx, double by, double bz,
                             double nx, double ny, double nz) {
        double sp = nx * px + ny * py + nz * pz;
        double sq = nx * qx + ny * qy + nz * qz;
        boolean pOn = Math.abs(sp) < DEGENERATE, qOn = Math.abs(sq) < DEGENERATE;
        if (pOn && qOn) {
            return Crossing.DEGENERATE; // the path runs along the edge's great circle
        }
        if (pOn || qOn || (sp > 0) == (sq > 0)) {
            return Crossing.NONE;
        }
        double ta = kx * ax + ky * ay + kz * az;
        double tb = kx * bx + ky * by + kz * bz;
        if (Math.abs(ta) < DEGENERATE || Math.abs(tb) < DEGENERATE) {
            return Crossing.DEGENERATE; // the path's great circle passes through a vertex
        }
        boolean cross = (sp < 0) == (ta > 0) && (ta > 0) == (tb < 0);
        return cross ? Crossing.CROSS : Crossing.NONE;
    }
}
