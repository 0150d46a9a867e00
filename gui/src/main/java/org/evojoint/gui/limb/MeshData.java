package org.evojoint.gui.limb;

import java.util.Arrays;
import java.util.Objects;

/**
 * A triangle mesh as plain arrays, in the layout of JavaFX's {@code TriangleMesh} with the default vertex format,
 * so that the view copies it in one call and the models build and test it without the toolkit. Immutable (the
 * arrays are copied in and out).
 *
 * @param points    {@code x, y, z} per vertex
 * @param texCoords {@code u, v} per texture coordinate; {@code u} indexes a 1-D palette ({@link Palette})
 * @param faces     {@code p0, t0, p1, t1, p2, t2} per triangle: vertex and texture-coordinate indices
 */
public record MeshData(float[] points, float[] texCoords, int[] faces) {

    /** The mesh without any triangle. */
    public static final MeshData EMPTY = new MeshData(new float[0], new float[0], new int[0]);

    public MeshData {
        Objects.requireNonNull(points, "points");
        Objects.requireNonNull(texCoords, "texCoords");
        Objects.requireNonNull(faces, "faces");
        if (points.length % 3 != 0 || texCoords.length % 2 != 0 || faces.length % 6 != 0) {
            throw new IllegalArgumentException("a mesh needs 3 floats per point, 2 per texture coordinate and 6 ints"
                    + " per face");
        }
        points = points.clone();
        texCoords = texCoords.clone();
        faces = faces.clone();
    }

    @Override
    public float[] points() {
        return points.clone();
    }

    @Override
    public float[] texCoords() {
        return texCoords.clone();
    }

    @Override
    public int[] faces() {
        return faces.clone();
    }

    public int vertexCount() {
        return points.length / 3;
    }

    public int texCoordCount() {
        return texCoords.length / 2;
    }

    public int faceCount() {
        return faces.length / 6;
    }

    public boolean isEmpty() {
        return faces.length == 0;
    }

    /** Vertex {@code i} as {@code {x, y, z}}. */
    public float[] point(int i) {
        return Arrays.copyOfRange(points, 3 * i, 3 * i + 3);
    }

    /** The palette coordinate {@code u} of face {@code f}'s first vertex (every vertex of a face shares it here). */
    public float faceU(int f) {
        return texCoords[2 * faces[6 * f + 1]];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof MeshData m && Arrays.equals(points, m.points) && Arrays.equals(texCoords, m.texCoords)
                && Arrays.equals(faces, m.faces);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * Arrays.hashCode(points) + Arrays.hashCode(texCoords)) + Arrays.hashCode(faces);
    }

    @Override
    public String toString() {
        return "MeshData[" + vertexCount() + " vertices, " + faceCount() + " faces]";
    }
}
