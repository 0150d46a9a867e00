package org.evojoint.gui.limb;

import java.util.Arrays;
import java.util.List;

import org.evojoint.quaternion.Vec3;

/**
 * Builds the few meshes that draw thousands of patterns: every marker or curve of one kind goes into one mesh,
 * its colour a texture coordinate into a {@link Palette}, so that the scene has a handful of nodes however many
 * patterns it shows (one node per pattern makes orbiting a 5000-pattern scene crawl).
 *
 * <p>Shapes: {@link #octahedra} for coloured points (seen alike from every side); {@link #crosses} for the
 * paper's 'x' and '+' marks, flat in the sphere's tangent plane; {@link #ribbons} for arcs, flat in the tangent
 * plane, optionally dashed; {@link #tube} for the boundary, round so that it reads from any side. Meshes are
 * meant to be drawn without back-face culling. Not thread-safe; a builder makes one mesh.
 */
public final class Meshes {

    private float[] points = new float[96];
    private float[] tex = new float[32];
    private int[] faces = new int[96];
    private int np, nt, nf; // floats, floats and ints used

    /** The mesh built so far. */
    public MeshData build() {
        return new MeshData(Arrays.copyOf(points, np), Arrays.copyOf(tex, nt), Arrays.copyOf(faces, nf));
    }

    /** Adds the texture coordinate {@code (u, 0.5)}; returns its index. */
    public int color(float u) {
        if (nt + 2 > tex.length) {
            tex = Arrays.copyOf(tex, 2 * tex.length);
        }
        tex[nt++] = u;
        tex[nt++] = 0.5f;
        return nt / 2 - 1;
    }

    private int point(double x, double y, double z) {
        if (np + 3 > points.length) {
            points = Arrays.copyOf(points, 2 * points.length);
        }
        points[np++] = (float) x;
        points[np++] = (float) y;
        points[np++] = (float) z;
        return np / 3 - 1;
    }

    private int point(Vec3 v) {
        return point(v.x(), v.y(), v.z());
    }

    private void face(int a, int b, int c, int t) {
        if (nf + 6 > faces.length) {
            faces = Arrays.copyOf(faces, 2 * faces.length);
        }
        faces[nf++] = a;
        faces[nf++] = t;
        faces[nf++] = b;
        faces[nf++] = t;
        faces[nf++] = c;
        faces[nf++] = t;
    }

    private void quad(int a, int b, int c, int d, int t) {
        face(a, b, c, t);
        face(a, c, d, t);
    }

    /** Vertices added per octahedron. */
    public static final int OCTAHEDRON_VERTICES = 6;
    /** Faces added per octahedron. */
    public static final int OCTAHEDRON_FACES = 8;

    /**
     * An octahedron of half-diagonal {@code size} centred on each point {@code xyz[3i..3i+2]} of the first
     * {@code n}, coloured {@code u[i]}: {@value #OCTAHEDRON_VERTICES} vertices, {@value #OCTAHEDRON_FACES} faces
     * and one texture coordinate per point, so that face {@code f} belongs to point {@code f / 8}.
     */
    public Meshes octahedra(double[] xyz, int n, float[] u, double size) {
        for (int i = 0; i < n; i++) {
            double x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
            int t = color(u[i]);
            int px = point(x + size, y, z), mx = point(x - size, y, z);
            int py = point(x, y + size, z), my = point(x, y - size, z);
            int pz = point(x, y, z + size), mz = point(x, y, z - size);
            face(px, py, pz, t);
            face(py, mx, pz, t);
            face(mx, my, pz, t);
            face(my, px, pz, t);
            face(py, px, mz, t);
            face(mx, py, mz, t);
            face(my, mx, mz, t);
            face(px, my, mz, t);
        }
        return this;
    }

    /**
     * A flat cross of half-length {@code size} and width {@code width} in the tangent plane at each unit point
     * of the first {@code n} of {@code xyz}, lifted by {@code lift} off the sphere: '+' when not {@code diagonal},
     * 'x' when it is; two quads (8 vertices, 4 faces) per point, all coloured {@code u}.
     */
    public Meshes crosses(double[] xyz, int n, boolean diagonal, double size, double width, double lift, float u) {
        int t = color(u);
        for (int i = 0; i < n; i++) {
            Vec3 p = new Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
            Vec3[] tt = SphereGeometry.tangents(p);
            Vec3 a = tt[0], b = tt[1];
            if (diagonal) {
                a = tt[0].plus(tt[1]).times(Math.sqrt(0.5));
                b = tt[0].minus(tt[1]).times(Math.sqrt(0.5));
            }
            Vec3 c = p.times(1 + lift);
            bar(c, a.times(size), b.times(width / 2), t);
            bar(c, b.times(size), a.times(width / 2), t);
        }
        return this;
    }

    private void bar(Vec3 c, Vec3 along, Vec3 across, int t) {
        quad(point(c.minus(along).minus(across)), point(c.plus(along).minus(across)),
                point(c.plus(along).plus(across)), point(c.minus(along).plus(across)), t);
    }

    /**
     * A ribbon of width {@code width} along the polyline {@code line} (unit points, lifted by {@code lift}), flat
     * in the sphere's tangent plane: one quad per segment, or per second segment when {@code dashed}, counted from
     * the end so that a dashed line always shows where it arrives.
     */
    public Meshes ribbons(List<Vec3> line, double width, double lift, boolean dashed, float u) {
        int t = color(u);
        int segments = line.size() - 1;
        for (int i = dashed ? (segments - 1) % 2 : 0; i >= 0 && i < segments; i += dashed ? 2 : 1) {
            Vec3 a = line.get(i).times(1 + lift), b = line.get(i + 1).times(1 + lift);
            Vec3 d = b.minus(a);
            Vec3 side = d.cross(a.plus(b));
            if (side.norm() == 0) {
                continue; // a zero-length segment has no direction to be wide across
            }
            bar(a.plus(b).times(0.5), d.times(0.5), side.normalize().times(width / 2), t);
        }
        return this;
    }

    /**
     * A tube of radius {@code radius} with {@code sides} sides along the polyline {@code line}, closed back to its
     * first point when {@code closed}: {@code sides} vertices per point, two faces per side per segment. Repeated
     * points (a limb that rests for some frames, or corrections that all end at one vertex of a polygon) are
     * dropped, as a zero-length segment has no direction; a line that is one point repeated draws nothing.
     */
    public Meshes tube(List<Vec3> given, boolean closed, double radius, int sides, float u) {
        if (given.size() < 2 || sides < 3) {
            throw new IllegalArgumentException("a tube needs 2 points and 3 sides, got " + given.size() + " and "
                    + sides);
        }
        List<Vec3> line = new java.util.ArrayList<>(given.size());
        for (Vec3 p : given) {
            if (line.isEmpty() || !p.equals(line.get(line.size() - 1))) {
                line.add(p);
            }
        }
        if (closed && line.size() > 1 && line.get(0).equals(line.get(line.size() - 1))) {
            line.remove(line.size() - 1);
        }
        int n = line.size();
        if (n < 2) {
            return this;
        }
        int t = color(u);
        int first = np / 3;
        for (int i = 0; i < n; i++) {
            Vec3 p = line.get(i);
            Vec3 prev = line.get(i > 0 ? i - 1 : closed ? n - 1 : i);
            Vec3 next = line.get(i < n - 1 ? i + 1 : closed ? 0 : i);
            Vec3 chord = next.minus(prev);
            if (chord.norm() == 0) { // a line that turns back on itself (A, B, A): the segment's own direction
                chord = next.equals(p) ? p.minus(prev) : next.minus(p);
            }
            Vec3 tangent = chord.normalize();
            Vec3 radial = p.minus(tangent.times(p.dot(tangent))).normalize();
            Vec3 other = tangent.cross(radial);
            for (int k = 0; k < sides; k++) {
                double a = 2 * Math.PI * k / sides;
                point(p.plus(radial.times(radius * Math.cos(a))).plus(other.times(radius * Math.sin(a))));
            }
        }
        int segments = closed ? n : n - 1;
        for (int i = 0; i < segments; i++) {
            int r0 = first + i * sides, r1 = first + ((i + 1) % n) * sides;
            for (int k = 0; k < sides; k++) {
                int k1 = (k + 1) % sides;
                quad(r0 + k, r0 + k1, r1 + k1, r1 + k, t);
            }
        }
        return this;
    }
}
