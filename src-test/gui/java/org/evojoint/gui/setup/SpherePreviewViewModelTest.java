package org.evojoint.gui.setup;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;

/** The sphere preview's projection, its boundary curves and the click that adds a vertex, without a toolkit. */
class SpherePreviewViewModelTest {

    @Test
    void theUnturnedViewLooksDownMinusZWithYUp() {
        SphereProjection p = new SphereProjection(0, 0);
        assertPoint(p.project(Vec3.Z), 0, 0, 1);
        assertPoint(p.project(Vec3.X), 1, 0, 0);
        assertPoint(p.project(Vec3.Y), 0, 1, 0);
        assertThat(p.project(Vec3.Z.negate()).front()).isFalse();
        // a pitch of 90 degrees looks straight down on +Y; a yaw of 90 brings -X to the front
        assertPoint(new SphereProjection(0, 90).project(Vec3.Y), 0, 0, 1);
        assertPoint(new SphereProjection(90, 0).project(Vec3.X.negate()), 0, 0, 1);
        assertPoint(new SphereProjection(90, 0).project(Vec3.Z), 1, 0, 0);
    }

    @Property(tries = 300)
    void unprojectingAFrontPointGivesItsDirectionBack(@ForAll @DoubleRange(min = -180, max = 180) double yaw,
                                                      @ForAll @DoubleRange(min = -90, max = 90) double pitch,
                                                      @ForAll @DoubleRange(min = -1, max = 1) double x,
                                                      @ForAll @DoubleRange(min = -1, max = 1) double y) {
        SphereProjection p = new SphereProjection(yaw, pitch);
        if (x * x + y * y > 1) {
            assertThat(p.unproject(x, y)).isEmpty();
            return;
        }
        Vec3 v = p.unproject(x, y).orElseThrow();
        assertThat(v.norm()).isCloseTo(1, within(1e-12));
        SphereProjection.Point back = p.project(v);
        assertThat(back.x()).isCloseTo(x, within(1e-9));
        assertThat(back.y()).isCloseTo(y, within(1e-9));
        assertThat(back.front()).isTrue();
    }

    @Property(tries = 200)
    void theViewFacingADirectionShowsItInTheMiddle(@ForAll @DoubleRange(min = -1, max = 1) double x,
                                                   @ForAll @DoubleRange(min = -1, max = 1) double y,
                                                   @ForAll @DoubleRange(min = -1, max = 1) double z) {
        Vec3 c = new Vec3(x, y, z);
        if (c.norm() < 1e-3) {
            return;
        }
        assertPoint(SphereProjection.facing(c).project(c), 0, 0, 1);
    }

    @Test
    void facingTheCentreTiltsTheViewSoThatTheCentreIsSeenFromTheSide() {
        SetupViewModel setup = new SetupViewModel();
        SpherePreviewViewModel m = new SpherePreviewViewModel(setup);
        m.faceCenter(); // the default cone about +Y: looked at from 35 degrees off its axis
        SphereProjection.Point p = m.projectionProperty().get().project(Vec3.Y);
        assertThat(Math.toDegrees(Math.acos(p.depth()))).isCloseTo(SpherePreviewViewModel.FACE_TILT_DEG, within(1e-9));
        assertThat(p.x()).isCloseTo(0, within(1e-12));
        assertThat(p.y()).isGreaterThan(0);
    }

    @Test
    void turningKeepsThePitchWithinAQuarterTurn() {
        SphereProjection p = new SphereProjection(170, 80).turned(20, 30);
        assertThat(p.yawDeg()).isCloseTo(-170, within(1e-9));
        assertThat(p.pitchDeg()).isEqualTo(90);
    }

    @Test
    void theConeIsACircleAtItsRadiusFromItsCentre() {
        SetupViewModel setup = new SetupViewModel();
        setup.coneCenterProperty().set(new Vec3(1, 1, 0));
        setup.coneRadiusDegProperty().set(30);
        SpherePreviewViewModel m = new SpherePreviewViewModel(setup);
        List<List<Vec3>> curves = m.boundaryProperty().get();
        assertThat(curves).hasSize(1);
        Vec3 c = new Vec3(1, 1, 0).normalize();
        assertThat(m.centerProperty().get()).isEqualTo(c);
        for (Vec3 v : curves.get(0)) {
            assertThat(Math.toDegrees(v.angleTo(c))).isCloseTo(30, within(1e-9));
        }
        assertThat(curves.get(0).get(0)).isEqualTo(curves.get(0).get(curves.get(0).size() - 1));
        setup.coneRadiusDegProperty().set(0);
        assertThat(m.boundaryProperty().get()).isEmpty();
        assertThat(m.messageProperty().get()).startsWith("constraint.radiusDeg: ");
    }

    @Test
    void thePolygonsEdgesAreGreatCircleArcsBetweenItsVertices() throws Exception {
        SetupViewModel setup = new SetupViewModel();
        assertThat(setup.load(samples().resolve("irregular-shoulder.json"))).isTrue();
        SpherePreviewViewModel m = new SpherePreviewViewModel(setup);
        List<Vec3> vs = setup.vertices();
        List<List<Vec3>> edges = m.boundaryProperty().get();
        assertThat(edges).hasSize(vs.size());
        assertThat(m.verticesProperty().get()).hasSize(vs.size());
        for (int i = 0; i < vs.size(); i++) {
            Vec3 a = vs.get(i).normalize(), b = vs.get((i + 1) % vs.size()).normalize();
            List<Vec3> e = edges.get(i);
            assertThat(e.get(0).distanceTo(a)).isLessThan(1e-12);
            assertThat(e.get(e.size() - 1).distanceTo(b)).isLessThan(1e-12);
            Vec3 n = a.cross(b).normalize();
            for (int k = 0; k < e.size(); k++) {
                assertThat(e.get(k).dot(n)).isCloseTo(0, within(1e-12)); // on the edge's great circle
                assertThat(e.get(k).angleTo(a) + e.get(k).angleTo(b)).isCloseTo(a.angleTo(b), within(1e-9));
                if (k > 0) {
                    assertThat(Math.toDegrees(e.get(k).angleTo(e.get(k - 1)))).isLessThanOrEqualTo(
                            BoundaryCurves.STEP_DEG + 1e-9);
                }
            }
        }
        assertThat(m.messageProperty().get()).isEmpty();
        assertThat(m.limbAxisProperty().get().angleTo(Vec3.Y)).isCloseTo(Math.toRadians(30), within(1e-9));

        setup.moveVertexDown(0); // a crossing boundary: core's message, and the arcs still drawn
        assertThat(m.messageProperty().get()).isEqualTo(setup.errors().get("constraint.vertices"));
        assertThat(m.boundaryProperty().get()).hasSize(vs.size());
    }

    @Test
    void theValidRegionIsTheSamplesCoreContains() throws Exception {
        SetupViewModel setup = new SetupViewModel(); // a 45-degree cone about +Y
        SpherePreviewViewModel m = new SpherePreviewViewModel(setup);
        List<Vec3> valid = m.validPointsProperty().get();
        // the cone's cap is (1 - cos 45 deg) / 2 of the sphere: so is the share of evenly spread samples in it
        double share = valid.size() / (double) SpherePreviewViewModel.SAMPLES.size();
        assertThat(share).isCloseTo((1 - Math.cos(Math.toRadians(45))) / 2, within(0.005));
        assertThat(valid).allSatisfy(v -> assertThat(Math.toDegrees(v.angleTo(Vec3.Y))).isLessThanOrEqualTo(45 + 1e-6));

        assertThat(setup.load(samples().resolve("irregular-shoulder.json"))).isTrue();
        var shoulder = setup.config().orElseThrow().constraint().build();
        assertThat(m.validPointsProperty().get()).isNotEmpty()
                .allSatisfy(v -> assertThat(shoulder.contains(v.x(), v.y(), v.z())).isTrue())
                .hasSize((int) SpherePreviewViewModel.SAMPLES.stream()
                        .filter(v -> shoulder.contains(v.x(), v.y(), v.z())).count());
        setup.moveVertexDown(0); // degenerate: no region, the boundary still drawn
        assertThat(m.validPointsProperty().get()).isEmpty();
        assertThat(m.boundaryProperty().get()).isNotEmpty();
    }

    @Test
    void aClickAddsTheDirectionUnderItAsAVertex() {
        SetupViewModel setup = new SetupViewModel();
        SpherePreviewViewModel m = new SpherePreviewViewModel(setup);
        assertThat(m.addVertexAt(0, 0, 0)).as("a cone has no vertices").isFalse();
        setup.shapeProperty().set(ConstraintConfig.Shape.POLYGON);
        m.projectionProperty().set(new SphereProjection(0, 90)); // looking down on +Y
        double s = Math.sqrt(0.5);
        assertThat(m.addVertexAt(s, 0, 0)).isTrue();
        assertThat(m.addVertexAt(0, -s, 1)).isTrue();
        assertThat(m.addVertexAt(-s, 0, 2)).isTrue();
        assertThat(m.addVertexAt(0.9, 0.9, 0)).as("off the sphere").isFalse();
        assertThat(setup.vertices()).hasSize(3);
        // seen from above (-Z up the screen), screen (s, 0) is (s, s, 0) and screen (0, -s) is (0, s, s)
        assertThat(setup.vertices().get(0).distanceTo(new Vec3(s, s, 0))).isLessThan(1e-12);
        assertThat(setup.vertices().get(1).distanceTo(new Vec3(0, s, s))).isLessThan(1e-12);
        assertThat(m.addVertexAt(0, s, 0)).isTrue(); // inserted first, closing the square the other way round
        assertThat(setup.vertices().get(0).distanceTo(new Vec3(0, s, -s))).isLessThan(1e-12);
        assertThat(setup.errors()).isEmpty(); // a square about +Y, the polygon centre's default
        assertThat(m.boundaryProperty().get()).hasSize(4);
    }

    @Test
    void draggingTurnsTheViewByHalfADegreePerPixelOfALargeSphere() {
        SpherePreviewViewModel m = new SpherePreviewViewModel(new SetupViewModel());
        m.projectionProperty().set(new SphereProjection(0, 0));
        m.drag(20, -10, 200);
        assertThat(m.projectionProperty().get()).isEqualTo(new SphereProjection(10, -5));
        m.drag(20, 0, 100);
        assertThat(m.projectionProperty().get().yawDeg()).isCloseTo(30, within(1e-12));
    }

    private static void assertPoint(SphereProjection.Point p, double x, double y, double depth) {
        assertThat(p.x()).isCloseTo(x, within(1e-12));
        assertThat(p.y()).isCloseTo(y, within(1e-12));
        assertThat(p.depth()).isCloseTo(depth, within(1e-12));
    }

    private static Path samples() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isDirectory(p.resolve("samples")) && Files.exists(p.resolve("pom.xml"))) {
                return p.resolve("samples");
            }
        }
        throw new IllegalStateException("no samples/ above " + Path.of("").toAbsolutePath());
    }
}
