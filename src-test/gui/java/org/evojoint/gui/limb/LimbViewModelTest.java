package org.evojoint.gui.limb;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.constraint.Correction;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.PatternSet;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;

/** The limb view's model without the toolkit, on the bundled samples. */
class LimbViewModelTest {

    @Test
    void theTestPatternsAreOneMeshColouredByTheirError() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", true, true));
        LimbScene s = m.sceneProperty().get();
        assertThat(s.testCount()).isEqualTo(1000);
        MeshData mesh = m.testMeshProperty().get();
        assertThat(mesh.vertexCount()).isEqualTo(6 * 1000);
        assertThat(mesh.faceCount()).isEqualTo(8 * 1000);
        int worst = s.byDecreasingError()[0], best = s.byDecreasingError()[999];
        assertThat(s.error(worst)).isEqualTo(s.maxError());
        assertThat(s.error(best)).isEqualTo(s.minError());
        Palette p = PatternMeshes.ERROR_PALETTE;
        // the largest error gets the ramp's lightest colour, the smallest its darkest, on either scale
        assertThat(p.index(mesh.faceU(8 * worst))).isEqualTo(Palette.RAMP - 1);
        assertThat(p.index(mesh.faceU(8 * best + 5))).isZero();
        m.logScaleProperty().set(false);
        MeshData linear = m.testMeshProperty().get();
        assertThat(p.index(linear.faceU(8 * worst))).isEqualTo(Palette.RAMP - 1);
        assertThat(p.index(linear.faceU(8 * best))).isZero();
        int i = s.byDecreasingError()[500];
        assertThat(p.index(linear.faceU(8 * i))).isEqualTo(
                Palette.errorRamp().indexOn(s.error(i), s.minError(), s.maxError()));
    }

    /** The status line gives the test split's metrics, the very figures the run recorded in the net file. */
    @Test
    void theTestSplitsMetricsAreThoseTheNetFileRecorded() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", true, true));
        var recorded = LimbFixtures.net("regular-cone-20").net().provenance().path("metrics").path("test");
        var report = m.sceneProperty().get().testReport().orElseThrow();
        assertThat(report.patterns()).isEqualTo(recorded.path("patterns").asInt());
        assertThat(report.meanPythagorean()).isEqualTo(recorded.path("meanPythagorean").asDouble());
        assertThat(report.mse()).isEqualTo(recorded.path("mse").asDouble());
        assertThat(report.confusion().accuracy()).isEqualTo(recorded.path("confusion").path("accuracy").asDouble());
        assertThat(m.statusProperty().get())
                .startsWith("test split (1000 patterns): mean endpoint error 0.0030 (max 0.1500), MSE 2.01e-05")
                .contains("validity accuracy 99.5 %");
    }

    @Test
    void errorsAndCorrectionsAreTheCoresForEachPattern() {
        var w = LimbFixtures.workspace("irregular-shoulder", true, true);
        LimbScene s = new LimbViewModel(w).sceneProperty().get();
        PatternSet test = w.datasetProperty().get().dataset().test();
        NetworkCorrector single = new NetworkCorrector(w.netProperty().get().net());
        Vec3 axis = single.joint().limb().restDirection();
        for (int i = 0; i < test.size(); i += 37) {
            Quaternion q = test.input(i).normalize();
            CorrectionComparison c = single.compare(q);
            Correction exact = single.joint().correct(q);
            assertThat(s.testEndpoint(i)).isEqualTo(q.rotate(axis));
            assertThat(s.idealEndpoint(i)).isEqualTo(exact.corrected().rotate(axis));
            assertThat(s.networkEndpoint(i)).isEqualTo(c.netCorrected().rotate(axis));
            assertThat(s.error(i)).isEqualTo(c.endpointDistance());
            assertThat(s.valid(i)).isEqualTo(exact.valid());
        }
    }

    @Test
    void arcsEndAtTheExactAndTheNetworkCorrectedEndpoints() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", true, true));
        LimbScene s = m.sceneProperty().get();
        int i = s.byDecreasingError()[0];
        m.pickFace(8 * i + 3);
        assertThat(m.pickedProperty().get()).isEqualTo(i);
        assertThat(m.arcsProperty().get()).isEqualTo(ArcSelection.PICKED);
        assertThat(m.arcPatterns()).containsExactly(i);
        MeshData arcs = m.arcMeshProperty().get();
        Vec3 ideal = s.idealEndpoint(i), net = s.networkEndpoint(i);
        // the ribbon's quads straddle their segment: the end of the last dashed or solid quad is the corrected point
        assertThat(nearestVertex(arcs, ideal.times(1 + PatternMeshes.LIFT))).isLessThan(PatternMeshes.ARC_WIDTH);
        assertThat(nearestVertex(arcs, net.times(1 + PatternMeshes.LIFT / 2))).isLessThan(PatternMeshes.ARC_WIDTH);
        assertThat(SphereGeometry.arc(s.testEndpoint(i), ideal)).last().isEqualTo(ideal);
        // two colours: the ideal's and the network's
        assertThat(arcs.faceU(0)).isEqualTo(PatternMeshes.ARC_PALETTE.u(0));
        assertThat(arcs.faceU(arcs.faceCount() - 1)).isEqualTo(PatternMeshes.ARC_PALETTE.u(1));
    }

    private static double nearestVertex(MeshData m, Vec3 p) {
        double best = Double.POSITIVE_INFINITY;
        for (int v = 0; v < m.vertexCount(); v++) {
            float[] a = m.point(v);
            best = Math.min(best, new Vec3(a[0], a[1], a[2]).distanceTo(p));
        }
        return best;
    }

    @Test
    void arcSelectionsPickTheirPatterns() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", true, true));
        LimbScene s = m.sceneProperty().get();
        m.arcsProperty().set(ArcSelection.WORST);
        m.worstCountProperty().set(7);
        assertThat(m.arcPatterns()).containsExactly(java.util.Arrays.copyOf(s.byDecreasingError(), 7));
        m.arcsProperty().set(ArcSelection.ALL);
        int invalid = 0;
        for (int i = 0; i < s.testCount(); i++) {
            invalid += s.valid(i) ? 0 : 1;
        }
        assertThat(m.arcPatterns()).hasSize(invalid);
        m.arcsProperty().set(ArcSelection.NONE);
        assertThat(m.arcMeshProperty().get().isEmpty()).isTrue();
    }

    @Test
    void markersAreShownOnDemand() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", true, true));
        assertThat(m.trainingMeshProperty().get().isEmpty()).isTrue();
        m.showTrainingProperty().set(true);
        m.showValidationProperty().set(true);
        assertThat(m.trainingMeshProperty().get().faceCount()).isEqualTo(4 * 1000);
        assertThat(m.validationMeshProperty().get().faceCount()).isEqualTo(4 * 500);
        m.showTestProperty().set(false);
        assertThat(m.testMeshProperty().get().isEmpty()).isTrue();
    }

    @Test
    void draggingPosesTheEndpointWithTheTwistAndCorrectsItLive() {
        var w = LimbFixtures.workspace("irregular-shoulder", true, true);
        LimbViewModel m = new LimbViewModel(w);
        Vec3 axis = m.restDirection();
        Vec3 target = new Vec3(0.2, -0.3, 0.93).normalize();
        m.twistDegProperty().set(30);
        m.dragTo(target);
        LimbReadout r = m.readoutProperty().get();
        assertThat(r.endpoint().distanceTo(target)).isLessThan(1e-12);
        assertThat(Math.toDegrees(SphereGeometry.twist(r.orientation(), axis))).isCloseTo(30, within(1e-9));
        NetworkCorrector c = new NetworkCorrector(w.netProperty().get().net());
        assertThat(r.exact()).isEqualTo(c.joint().correct(r.orientation()));
        assertThat(r.comparison()).isEqualTo(c.compare(r.orientation()));
        assertThat(r.exact().valid()).isFalse();
        assertThat(r.verdict()).startsWith("exact: invalid (");
        assertThat(r.difference()).contains(String.format(java.util.Locale.ROOT, "%.3f deg apart",
                r.comparison().angleDeg()));
        // turning the twist keeps the endpoint
        m.twistDegProperty().set(-120);
        LimbReadout t = m.readoutProperty().get();
        assertThat(t.endpoint().distanceTo(target)).isLessThan(1e-12);
        assertThat(Math.toDegrees(SphereGeometry.twist(t.orientation(), axis))).isCloseTo(-120, within(1e-9));
        m.resetLimb();
        assertThat(m.readoutProperty().get().orientation()).isEqualTo(Quaternion.IDENTITY);
        assertThat(m.readoutProperty().get().exact().valid()).isTrue();
    }

    @Test
    void orientationFromEndpointAndTwistRoundTrips() {
        Vec3 axis = new Vec3(0.5, 0.8660254038, 0);
        java.util.Random r = new java.util.Random(7);
        for (int k = 0; k < 200; k++) {
            Vec3 u = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).normalize();
            double twist = (r.nextDouble() * 2 - 1) * Math.PI * 0.999;
            Quaternion q = SphereGeometry.orientation(axis, u, twist);
            assertThat(q.norm()).isCloseTo(1, within(1e-12));
            assertThat(q.rotate(axis.normalize()).distanceTo(u)).isLessThan(1e-9);
            assertThat(SphereGeometry.twist(q, axis)).isCloseTo(twist, within(1e-9));
        }
    }

    @Test
    void withoutANetThePatternsAreUnratedAndOnlyTheExactVerdictIsGiven() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("regular-cone-20", false, true));
        LimbScene s = m.sceneProperty().get();
        assertThat(s.hasNet()).isFalse();
        MeshData mesh = m.testMeshProperty().get();
        assertThat(PatternMeshes.ERROR_PALETTE.index(mesh.faceU(0))).isEqualTo(Palette.RAMP);
        int[] order = s.byDecreasingError();
        assertThat(s.testEndpoint(order[0]).angleTo(s.idealEndpoint(order[0])))
                .isGreaterThanOrEqualTo(s.testEndpoint(order[1]).angleTo(s.idealEndpoint(order[1])));
        assertThat(s.valid(order[order.length - 1])).isTrue(); // valid patterns need no correction: last
        m.dragTo(Vec3.X);
        assertThat(m.readoutProperty().get().hasNet()).isFalse();
        assertThat(m.readoutProperty().get().verdict()).startsWith("exact: invalid");
    }

    @Test
    void aNetAloneShowsItsBoundaryAndTheLimb() {
        LimbViewModel m = new LimbViewModel(LimbFixtures.workspace("irregular-shoulder", true, false));
        assertThat(m.sceneProperty().get().testCount()).isZero();
        assertThat(m.boundaryMeshProperty().get().isEmpty()).isFalse();
        assertThat(m.readoutProperty().get().hasNet()).isTrue();
        assertThat(m.statusProperty().get()).isEmpty();
    }

    @Test
    void nothingShownSaysWhatToOpen() {
        Workspace w = new Workspace(UiThread.sameThread(), Background.inline());
        LimbViewModel m = new LimbViewModel(w);
        assertThat(m.sceneProperty().get()).isNull();
        assertThat(m.readoutProperty().get()).isNull();
        assertThat(m.statusProperty().get()).contains("open a net");
        ShownNet net = LimbFixtures.net("regular-cone-20");
        w.netProperty().set(net);
        assertThat(m.sceneProperty().get().label()).isEqualTo(net.label());
    }

    @Test
    void aLaterNetWinsOverAnEarlierOneStillBeingEvaluated() {
        java.util.List<Runnable> queued = new java.util.ArrayList<>();
        Workspace w = new Workspace(UiThread.sameThread(), queued::add);
        LimbViewModel m = new LimbViewModel(w);
        w.netProperty().set(LimbFixtures.net("regular-cone-20"));
        w.netProperty().set(LimbFixtures.net("irregular-shoulder"));
        assertThat(queued).hasSize(2);
        queued.get(1).run();
        queued.get(0).run(); // the earlier evaluation finishes last: ignored
        assertThat(m.sceneProperty().get().label()).isEqualTo("irregular-shoulder.net.json");
    }
}
