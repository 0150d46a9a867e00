package org.evojoint.gui.limb;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * Curves on the unit sphere for drawing: a constraint's boundary and great-circle arcs as polylines, and the
 * orientation that puts the limb's endpoint at a direction with a given twist. Drawing only: what is valid and
 * what a correction is stay the core's ({@code org.evojoint.constraint}).
 */
public final class SphereGeometry {

    /** Angle between successive points of a drawn curve: fine enough that the polyline reads as a curve. */
    public static final double STEP = Math.toRadians(2);

    private SphereGeometry() {
    }

    /**
     * The boundary of {@code c} as a closed polyline (the last point is not repeated): a cone's circle at its
     * radius from the centre, or a polygon's minor great-circle arcs from vertex to vertex.
     */
    public static List<Vec3> boundary(Constraint c) {
        if (c instanceof ConeConstraint cone) {
            Vec3 centre = cone.center();
            Vec3 e1 = centre.anyPerpendicular().normalize();
            Vec3 e2 = centre.cross(e1);
            double r = cone.radius();
            int n = Math.max(32, (int) Math.ceil(2 * Math.PI * Math.sin(r) / STEP));
            List<Vec3> out = new ArrayList<>(n);
            for (int i = 0; i < n; i++) {
                double phi = 2 * Math.PI * i / n;
                out.add(centre.times(Math.cos(r)).plus(e1.times(Math.sin(r) * Math.cos(phi)))
                        .plus(e2.times(Math.sin(r) * Math.sin(phi))));
            }
            return out;
        }
        List<Vec3> v = ((PolygonConstraint) c).vertices();
        List<Vec3> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            List<Vec3> edge = arc(v.get(i), v.get((i + 1) % v.size()));
            out.addAll(edge.subList(0, edge.size() - 1));
        }
        return out;
    }

    /**
     * The minor great-circle arc from the unit direction {@code from} to {@code to}, both included, a point every
     * {@link #STEP} or less: the path of the limb endpoint under the minimal rotation between them (for antipodes,
     * the core's deterministic choice of axis).
     */
    public static List<Vec3> arc(Vec3 from, Vec3 to) {
        double angle = from.angleTo(to);
        int n = Math.max(1, (int) Math.ceil(angle / STEP));
        List<Vec3> out = new ArrayList<>(n + 1);
        out.add(from);
        if (angle == 0) {
            out.add(to);
            return out;
        }
        Vec3 axis = Quaternion.between(from, to).axis();
        for (int i = 1; i < n; i++) {
            out.add(Quaternion.fromAxisAngle(axis, angle * i / n).rotate(from));
        }
        out.add(to);
        return out;
    }

    /**
     * The orientation whose limb endpoint is the direction {@code endpoint} and whose twist about the limb's rest
     * direction {@code axis} is {@code twistRad}: {@code swing * twist} (docs/conventions.md), with the swing the
     * minimal rotation from {@code axis} to {@code endpoint}.
     */
    public static Quaternion orientation(Vec3 axis, Vec3 endpoint, double twistRad) {
        Vec3 a = axis.normalize();
        Quaternion swing = Quaternion.between(a, endpoint.normalize());
        return swing.multiply(Quaternion.fromAxisAngle(a, twistRad)).normalize();
    }

    /** The twist in radians, in (-pi, pi], of {@code q} about the limb's rest direction {@code axis}. */
    public static double twist(Quaternion q, Vec3 axis) {
        Vec3 a = axis.normalize();
        return q.swingTwist(a).twistAngle(a);
    }

    /** A unit tangent at the unit direction {@code p} and its partner {@code p x t}: a frame for flat markers. */
    static Vec3[] tangents(Vec3 p) {
        Vec3 ref = Math.abs(p.y()) < 0.9 ? Vec3.Y : Vec3.X;
        Vec3 t1 = p.cross(ref).normalize();
        return new Vec3[] {t1, p.cross(t1)};
    }
}
