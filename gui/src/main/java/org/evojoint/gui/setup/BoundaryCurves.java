package org.evojoint.gui.setup;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.quaternion.Vec3;

/**
 * Points along a constraint's boundary, for drawing it: the cone's circle, or the polygon's edges as minor
 * great-circle arcs between consecutive vertices (the boundary core's {@code PolygonConstraint} tests against).
 * Each curve is a list of unit directions, consecutive ones at most {@link #STEP_DEG} apart.
 */
public final class BoundaryCurves {

    /** The largest angle between consecutive points of a curve, in degrees. */
    public static final double STEP_DEG = 2;

    private BoundaryCurves() {
    }

    /** The circle at {@code radiusDeg} from {@code center}, closed (its last point is its first). */
    public static List<Vec3> circle(Vec3 center, double radiusDeg) {
        Vec3 c = center.normalize();
        Vec3 t1 = c.anyPerpendicular();
        Vec3 t2 = c.cross(t1);
        double r = Math.toRadians(radiusDeg);
        int n = (int) Math.ceil(360 / STEP_DEG);
        List<Vec3> out = new ArrayList<>(n + 1);
        for (int i = 0; i <= n; i++) {
            double phi = 2 * Math.PI * (i % n) / n;
            Vec3 t = t1.times(Math.cos(phi)).plus(t2.times(Math.sin(phi)));
            out.add(c.times(Math.cos(r)).plus(t.times(Math.sin(r))).normalize());
        }
        return out;
    }

    /**
     * The minor arc from {@code a} to {@code b} (normalised here), both ends included; empty when the arc is not
     * defined, the two being the same or antipodal directions.
     */
    public static List<Vec3> arc(Vec3 a, Vec3 b) {
        Vec3 u = a.normalize(), v = b.normalize();
        double angle = u.angleTo(v);
        if (angle < 1e-9 || angle > Math.PI - 1e-9) {
            return List.of();
        }
        int n = Math.max(1, (int) Math.ceil(Math.toDegrees(angle) / STEP_DEG));
        double sin = Math.sin(angle);
        List<Vec3> out = new ArrayList<>(n + 1);
        for (int i = 0; i <= n; i++) {
            double t = angle * i / n;
            out.add(u.times(Math.sin(angle - t) / sin).plus(v.times(Math.sin(t) / sin)).normalize());
        }
        return out;
    }

    /**
     * The polygon's edges, one curve per defined edge, the last vertex joined to the first. Vertices that are not
     * directions are left out, so that a polygon being edited still shows what it has.
     */
    public static List<List<Vec3>> polygon(List<Vec3> vertices) {
        List<Vec3> vs = vertices.stream().filter(v -> v != null && v.isFinite() && v.norm() > 0).toList();
        List<List<Vec3>> out = new ArrayList<>();
        if (vs.size() < 2) {
            return out;
        }
        for (int i = 0; i < vs.size(); i++) {
            List<Vec3> edge = arc(vs.get(i), vs.get((i + 1) % vs.size()));
            if (!edge.isEmpty()) {
                out.add(edge);
            }
            if (vs.size() == 2) {
                break; // two vertices: one edge, not the same one twice
            }
        }
        return out;
    }
}
