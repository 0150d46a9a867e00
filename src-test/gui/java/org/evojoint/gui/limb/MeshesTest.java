package org.evojoint.gui.limb;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** Mesh building: counts per marker, colours as texture coordinates, curves on the sphere. */
class MeshesTest {

    private static double[] points(int n) {
        double[] p = new double[3 * n];
        for (int i = 0; i < n; i++) {
            Vec3 v = new Vec3(Math.cos(i), Math.sin(i), 0.3 * i % 1).normalize();
            p[3 * i] = v.x();
            p[3 * i + 1] = v.y();
            p[3 * i + 2] = v.z();
        }
        return p;
    }

    @Test
    void octahedraHaveSixVerticesEightFacesAndOneColourPerPoint() {
        int n = 5000;
        float[] u = new float[n];
        for (int i = 0; i < n; i++) {
            u[i] = i / (float) n;
        }
        MeshData m = new Meshes().octahedra(points(n), n, u, 0.01).build();
        assertThat(m.vertexCount()).isEqualTo(6 * n);
        assertThat(m.faceCount()).isEqualTo(8 * n);
        assertThat(m.texCoordCount()).isEqualTo(n);
        // face f belongs to point f / 8 and carries its colour
        assertThat(m.faceU(8 * 1234 + 7)).isEqualTo(u[1234]);
        assertThat(m.faceU(8 * 1235)).isEqualTo(u[1235]);
        // the vertices lie at the given size around the point
        float[] v = m.point(6 * 42);
        double[] p = points(n);
        assertThat(v[0]).isCloseTo((float) (p[3 * 42] + 0.01), within(1e-6f));
    }

    @Test
    void crossesAreTwoQuadsInTheTangentPlane() {
        int n = 300;
        double[] p = points(n);
        MeshData plus = new Meshes().crosses(p, n, false, 0.02, 0.004, 0, 0.5f).build();
        MeshData x = new Meshes().crosses(p, n, true, 0.02, 0.004, 0, 0.5f).build();
        assertThat(plus.vertexCount()).isEqualTo(8 * n);
        assertThat(plus.faceCount()).isEqualTo(4 * n);
        assertThat(x.faceCount()).isEqualTo(4 * n);
        // every vertex is in the tangent plane at its point: (v - p) . p = 0
        for (int i = 0; i < n; i++) {
            Vec3 c = new Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
            for (int k = 0; k < 8; k++) {
                float[] v = plus.point(8 * i + k);
                assertThat(new Vec3(v[0], v[1], v[2]).minus(c).dot(c)).isCloseTo(0, within(1e-6));
            }
        }
    }

    @Test
    void aRibbonHasAQuadPerSegmentAndHalfAsManyDashed() {
        List<Vec3> arc = SphereGeometry.arc(Vec3.X, Vec3.Y); // 90 degrees in 2-degree steps: 45 segments
        assertThat(arc).hasSize(46);
        assertThat(new Meshes().ribbons(arc, 0.01, 0, false, 0.5f).build().faceCount()).isEqualTo(2 * 45);
        assertThat(new Meshes().ribbons(arc, 0.01, 0, true, 0.5f).build().faceCount()).isEqualTo(2 * 23);
    }

    @Test
    void aClosedTubeHasTwoFacesPerSidePerSegment() {
        List<Vec3> circle = SphereGeometry.boundary(ConeConstraint.ofDegrees(Vec3.Y, 20));
        MeshData m = new Meshes().tube(circle, true, 0.01, 6, 0.5f).build();
        assertThat(m.vertexCount()).isEqualTo(6 * circle.size());
        assertThat(m.faceCount()).isEqualTo(2 * 6 * circle.size());
    }

    @Test
    void aTubeSkipsRepeatedPointsAndDrawsNothingForOnePointRepeated() {
        // a track whose limb rests, or whose corrections all end at one vertex, repeats points
        List<Vec3> arc = SphereGeometry.arc(Vec3.X, Vec3.Y);
        List<Vec3> repeated = new java.util.ArrayList<>();
        for (Vec3 p : arc) {
            repeated.add(p);
            repeated.add(p);
        }
        MeshData once = new Meshes().tube(arc, false, 0.01, 6, 0.5f).build();
        MeshData twice = new Meshes().tube(repeated, false, 0.01, 6, 0.5f).build();
        assertThat(twice.points()).containsExactly(once.points());
        assertThat(twice.faces()).containsExactly(once.faces());
        assertThat(new Meshes().tube(List.of(Vec3.X, Vec3.X, Vec3.X), false, 0.01, 6, 0.5f).build().isEmpty())
                .isTrue();
        // a line that turns back on itself (a limb swinging out and back between two frames' endpoints)
        MeshData back = new Meshes().tube(List.of(Vec3.X, Vec3.Y, Vec3.X, Vec3.Y), false, 0.01, 6, 0.5f).build();
        assertThat(back.vertexCount()).isEqualTo(4 * 6);
        for (float f : back.points()) {
            assertThat(Float.isFinite(f)).isTrue();
        }
    }

    @Test
    void arcsRunOnTheSphereFromTheirStartToTheirEnd() {
        Vec3 a = new Vec3(1, 2, 3).normalize(), b = new Vec3(-2, 0.5, 1).normalize();
        List<Vec3> arc = SphereGeometry.arc(a, b);
        assertThat(arc.get(0)).isEqualTo(a);
        assertThat(arc.get(arc.size() - 1)).isEqualTo(b);
        for (int i = 1; i < arc.size(); i++) {
            assertThat(arc.get(i).norm()).isCloseTo(1, within(1e-12));
            assertThat(arc.get(i - 1).angleTo(arc.get(i))).isLessThanOrEqualTo(SphereGeometry.STEP + 1e-12);
            // on the great circle through a and b
            assertThat(arc.get(i).dot(a.cross(b).normalize())).isCloseTo(0, within(1e-12));
        }
    }

    @Test
    void theConeBoundaryLiesAtItsRadiusFromTheCentre() {
        Vec3 c = new Vec3(0.3, 1, -0.2).normalize();
        for (Vec3 p : SphereGeometry.boundary(ConeConstraint.ofDegrees(c, 35))) {
            assertThat(Math.toDegrees(p.angleTo(c))).isCloseTo(35, within(1e-9));
        }
    }

    @Test
    void paletteCoordinatesHitTheirTexelsCentres() {
        Palette p = Palette.errorRamp();
        assertThat(p.size()).isEqualTo(Palette.RAMP);
        for (int i = 0; i < p.size(); i++) {
            assertThat(p.index(p.u(i))).isEqualTo(i);
        }
        assertThat(p.rgb(0)).isEqualTo(0x440154);
        assertThat(p.rgb(Palette.RAMP - 1)).isEqualTo(0xfde725);
    }

    @Test
    void errorsMapOntoTheRampByTheirPlaceOnTheScale() {
        Palette p = Palette.errorRamp();
        assertThat(p.indexOn(0.1, 0.1, 0.5)).isZero();
        assertThat(p.indexOn(0.5, 0.1, 0.5)).isEqualTo(255);
        assertThat(p.indexOn(0.375, 0.25, 0.5)).isEqualTo(128);
        assertThat(p.indexOn(9, 0.1, 0.5)).isEqualTo(255);
        // logarithmic: 0.01 is halfway between 0.001 and 0.1
        assertThat(p.indexOnLog(0.01, 0.001, 0.1)).isEqualTo(128);
        assertThat(p.indexOnLog(0, 0, 0.1)).isZero();
        assertThat(p.indexOn(1, 1, 1)).isEqualTo(128);
    }
}
