package org.evojoint.constraint;

import java.util.ArrayList;
import java.util.List;
import java.util.function.DoubleFunction;
import java.util.function.DoubleUnaryOperator;

import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;

/**
 * Reference nearest-boundary search that shares no formula with production: each boundary curve is sampled by
 * its parameter (100 samples per edge, 360 around a cone; the distance along one edge, or around the circle, is
 * unimodal about its minimum, so the best sample's neighbours bracket it), the best sample is refined by
 * golden-section search on the distance, and the result is polished by bisection on the sign of the derivative
 * of {@code u . curve(t)} (golden-section alone stalls at ~1e-8 in the parameter because the distance is flat at
 * its minimum; the derivative is not).
 *
 * <p>For uniqueness the search collects every local minimum of the boundary distance: each edge's interior
 * minimum, and each vertex where the distance grows along both of its edges. The nearest point is clearly unique
 * when no other local minimum comes within 1e-7 rad of its distance.
 */
final class BruteForceBoundary {

    /** The nearest point and distance; whether it is clearly unique, and whether it clearly ties. */
    record Result(Vec3 point, double distance, boolean clearlyUnique, boolean clearlyTied) {
    }

    private record Minimum(Vec3 point, double distance) {
    }

    /** A refined point on a curve: its parameter, and whether it is an end of the parameter range. */
    private record Refined(double t, Vec3 point, double distance, boolean atEnd) {
    }

    private static final double GOLDEN = (Math.sqrt(5) - 1) / 2;

    private BruteForceBoundary() {
    }

    static Result polygon(List<Vec3> vertices, Vec3 u) {
        int n = vertices.size();
        List<Minimum> minima = new ArrayList<>();
        DoubleUnaryOperator[] slopes = new DoubleUnaryOperator[n];
        for (int i = 0; i < n; i++) {
            Vec3 a = vertices.get(i), b = vertices.get((i + 1) % n);
            double theta = a.angleTo(b);
            DoubleFunction<Vec3> curve = t -> Sampling.slerp(a, b, t).normalize();
            // d/dt (u . slerp(t)), up to the positive factor theta / sin(theta)
            slopes[i] = t -> u.dot(b.times(Math.cos(t * theta)).minus(a.times(Math.cos((1 - t) * theta))));
            Refined r = refine(curve, slopes[i], 0, 1, false, 100, u);
            if (!r.atEnd()) {
                minima.add(new Minimum(r.point(), r.distance()));
            }
        }
        for (int i = 0; i < n; i++) {
            // vertex i starts edge i (t = 0) and ends edge i - 1 (t = 1): a local minimum when u . point falls
            // moving away from it along both
            int prev = (i + n - 1) % n;
            if (slopes[i].applyAsDouble(0) <= 0 && slopes[prev].applyAsDouble(1) >= 0) {
                minima.add(new Minimum(vertices.get(i), vertices.get(i).angleTo(u)));
            }
        }
        Minimum best = minima.get(0);
        for (Minimum m : minima) {
            if (m.distance() < best.distance()) {
                best = m;
            }
        }
        boolean clearlyUnique = true, clearlyTied = false;
        for (Minimum m : minima) {
            double apart = m.point().distanceTo(best.point());
            if (apart > 1e-7 && m.distance() - best.distance() < 1e-7) {
                clearlyUnique = false;
            }
            if (apart > 1e-3 && m.distance() - best.distance() < 1e-14) {
                clearlyTied = true;
            }
        }
        return new Result(best.point(), best.distance(), clearlyUnique, clearlyTied);
    }

    static Result cone(Vec3 center, double radius, Vec3 u) {
        Vec3 c = center.normalize();
        Vec3[] f = Sampling.frame(c);
        DoubleFunction<Vec3> curve = phi -> c.times(Math.cos(radius))
                .plus(f[0].times(Math.sin(radius) * Math.cos(phi)))
                .plus(f[1].times(Math.sin(radius) * Math.sin(phi)));
        DoubleUnaryOperator slope = phi -> u.dot(f[1].times(Math.cos(phi)).minus(f[0].times(Math.sin(phi))));
        Refined best = refine(curve, slope, 0, 2 * Math.PI, true, 360, u);
        // the distance around the circle has one minimum, unless u is on the axis, where it is constant
        double lo = Double.POSITIVE_INFINITY, hi = 0;
        for (int k = 0; k < 360; k++) {
            double d = curve.apply(2 * Math.PI * k / 360).angleTo(u);
            lo = Math.min(lo, d);
            hi = Math.max(hi, d);
        }
        return new Result(best.point(), best.distance(), hi - lo > 1e-7, hi - lo < 1e-14);
    }

    /** The nearest point of {@code curve} on [lo, hi] to {@code u}: sample, golden-section, polish. */
    private static Refined refine(DoubleFunction<Vec3> curve, DoubleUnaryOperator slope, double lo, double hi,
                                  boolean periodic, int samples, Vec3 u) {
        double h = (hi - lo) / samples;
        int bestK = 0;
        double bestD = Double.POSITIVE_INFINITY;
        for (int k = 0; k <= samples; k++) {
            double d = curve.apply(lo + k * h).angleTo(u);
            if (d < bestD) {
                bestD = d;
                bestK = k;
            }
        }
        double a = lo + (bestK - 1) * h, b = lo + (bestK + 1) * h;
        if (!periodic) {
            a = Math.max(lo, a);
            b = Math.min(hi, b);
        }
        double bracketLo = a, bracketHi = b;
        double x1 = b - GOLDEN * (b - a), x2 = a + GOLDEN * (b - a);
        double f1 = curve.apply(x1).angleTo(u), f2 = curve.apply(x2).angleTo(u);
        for (int it = 0; it < 200 && b - a > 1e-12 * (hi - lo); it++) {
            if (f1 < f2) {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - GOLDEN * (b - a);
                f1 = curve.apply(x1).angleTo(u);
            } else {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + GOLDEN * (b - a);
                f2 = curve.apply(x2).angleTo(u);
            }
        }
        double t = (a + b) / 2;
        // polish: u . curve(t) is largest where its slope changes from + to -
        double pa = Math.max(bracketLo, t - 1e-6 * (hi - lo)), pb = Math.min(bracketHi, t + 1e-6 * (hi - lo));
        if (slope.applyAsDouble(pa) > 0 && slope.applyAsDouble(pb) < 0) {
            for (int it = 0; it < 200; it++) {
                double mid = (pa + pb) / 2;
                if (mid <= pa || mid >= pb) {
                    break;
                }
                if (slope.applyAsDouble(mid) > 0) {
                    pa = mid;
                } else {
                    pb = mid;
                }
            }
            t = (pa + pb) / 2;
        }
        Refined best = new Refined(t, curve.apply(t), curve.apply(t).angleTo(u), false);
        if (!periodic) { // a minimum at an end of the parameter range (a vertex)
            for (double end : new double[] {lo, hi}) {
                if (end >= bracketLo && end <= bracketHi) {
                    Vec3 p = curve.apply(end);
                    if (p.angleTo(u) <= best.distance()) {
                        best = new Refined(end, p, p.angleTo(u), true);
                    }
                }
            }
        }
        return best;
    }
}
