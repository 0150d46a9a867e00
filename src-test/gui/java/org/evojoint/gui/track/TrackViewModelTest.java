package org.evojoint.gui.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.evojoint.correction.BatchCorrection;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.OrientationCsv;
import org.evojoint.quaternion.Quaternion;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.evojoint.gui.limb.LimbFixtures;
import org.evojoint.gui.workspace.Workspace;

/** The track player's model without the toolkit, on the bundled sample track and net. */
class TrackViewModelTest {

    @TempDir
    Path tmp;

    static Path sampleTrack() {
        return LimbFixtures.samples().resolve("tracks/shoulder-circuit.csv");
    }

    private static TrackViewModel opened() {
        TrackViewModel m = new TrackViewModel(LimbFixtures.workspace("irregular-shoulder", true, false));
        m.open(sampleTrack());
        return m;
    }

    @Test
    void aTrackIsCorrectedFrameByFrameAsTheCoreCorrectsEachOrientation() {
        TrackViewModel m = opened();
        Track t = m.trackProperty().get();
        assertThat(t.size()).isEqualTo(240);
        assertThat(m.statusProperty().get()).contains("240 frames", t.invalidCount() + " invalid");
        assertThat(t.invalidCount()).isBetween(40, 200); // it leaves the constraint and comes back
        OrientationCsv csv = OrientationCsv.read(sampleTrack(), false);
        NetworkCorrector single = new NetworkCorrector(t.net());
        for (int i = 0; i < t.size(); i += 17) {
            double[] r = csv.q()[i];
            CorrectionComparison c = single.compare(new Quaternion(r[0], r[1], r[2], r[3]).normalize());
            assertThat(t.frame(i)).isEqualTo(c);
            assertThat(t.networkErrorDeg(i)).isEqualTo(c.angleDeg());
            assertThat(t.correctionDeg(i)).isEqualTo(Math.toDegrees(c.exact().correction().rotationAngle()));
            assertThat(t.exactEndpoint(i)).isEqualTo(c.exact().corrected().rotate(t.net().limbAxis()));
        }
    }

    @Test
    void playbackAdvancesBySpeedTimesFrameRateAndStopsAtTheEnd() {
        TrackViewModel m = opened();
        m.advance(1);
        assertThat(m.frameProperty().get()).as("paused: no motion").isZero();
        m.play();
        assertThat(m.playingProperty().get()).isTrue();
        m.advance(1);
        assertThat(m.frameProperty().get()).isEqualTo(30);
        m.speedProperty().set(2);
        m.advance(0.5);
        assertThat(m.frameProperty().get()).isEqualTo(60);
        m.speedProperty().set(0.25);
        for (int i = 0; i < 4; i++) {
            m.advance(0.1); // 0.75 frames each: three frames over four small steps
        }
        assertThat(m.frameProperty().get()).isEqualTo(63);
        m.pause();
        m.advance(10);
        assertThat(m.frameProperty().get()).isEqualTo(63);
        m.play();
        m.speedProperty().set(4);
        m.advance(100);
        assertThat(m.frameProperty().get()).isEqualTo(239);
        assertThat(m.playingProperty().get()).isFalse();
        m.play(); // from the end: starts again
        assertThat(m.frameProperty().get()).isZero();
        assertThat(m.playingProperty().get()).isTrue();
    }

    @Test
    void scrubbingMovesThePlaybackThere() {
        TrackViewModel m = opened();
        m.frameProperty().set(100);
        m.play();
        m.advance(0.1);
        assertThat(m.frameProperty().get()).isEqualTo(103);
        m.frameProperty().set(1000);
        assertThat(m.frameProperty().get()).isEqualTo(239);
        m.frameProperty().set(-5);
        assertThat(m.frameProperty().get()).isZero();
    }

    @Test
    void trailsReachBackTheirLength() {
        TrackViewModel m = opened();
        Track t = m.trackProperty().get();
        m.frameProperty().set(10);
        assertThat(m.trail(TrackViewModel.Kind.RAW)).hasSize(11);
        m.frameProperty().set(100);
        List<org.evojoint.quaternion.Vec3> exact = m.trail(TrackViewModel.Kind.EXACT);
        assertThat(exact).hasSize(61);
        assertThat(exact.get(60)).isEqualTo(t.exactEndpoint(100));
        assertThat(exact.get(0)).isEqualTo(t.exactEndpoint(40));
        assertThat(m.trail(TrackViewModel.Kind.NETWORK).get(60)).isEqualTo(t.networkEndpoint(100));
        m.trailLengthProperty().set(5);
        assertThat(m.trailMesh(TrackViewModel.Kind.RAW, 0.5f).faceCount()).isEqualTo(2 * 6 * 5); // 6 sides, 5 segments
        m.frameProperty().set(0);
        assertThat(m.trailMesh(TrackViewModel.Kind.RAW, 0.5f).isEmpty()).isTrue();
    }

    @Test
    void theExportIsBatchCorrectionsOutputByteForByte() throws IOException {
        TrackViewModel m = opened();
        Path out = tmp.resolve("gui.csv"), direct = tmp.resolve("core.csv");
        m.export(out);
        assertThat(m.statusProperty().get()).startsWith("wrote " + out + ": 240 orientations");
        Path net = LimbFixtures.samples().resolve("nets/irregular-shoulder.net.json");
        BatchCorrection.run(org.evojoint.netfile.NetFile.read(net), net.toString(), sampleTrack(), direct, false);
        assertThat(Files.readAllBytes(out)).isEqualTo(Files.readAllBytes(direct));
        // and the player showed the numbers the file holds: the angle column of row 77
        String row = Files.readAllLines(out).get(1 + 77);
        String[] f = row.split(",");
        assertThat(Double.parseDouble(f[f.length - 4])).isEqualTo(m.trackProperty().get().networkErrorDeg(77));
    }

    @Test
    void withoutANetTheUserIsToldToOpenOne() {
        TrackViewModel m = new TrackViewModel(LimbFixtures.workspace("irregular-shoulder", false, true));
        m.open(sampleTrack());
        assertThat(m.trackProperty().get()).isNull();
        assertThat(m.statusProperty().get()).contains("open a net file");
    }

    @Test
    void aNetShownLaterCorrectsTheOpenedTrack() {
        Workspace w = LimbFixtures.workspace("irregular-shoulder", false, false);
        TrackViewModel m = new TrackViewModel(w);
        m.open(sampleTrack());
        w.netProperty().set(LimbFixtures.net("irregular-shoulder"));
        assertThat(m.trackProperty().get().size()).isEqualTo(240);
    }

    @Test
    void aBadFileIsOneLineNamingTheProblem() throws IOException {
        Path bad = tmp.resolve("bad.csv");
        Files.writeString(bad, "frame,w,x,y,z\n0,1,0,0,0\n1,2,0,0,0\n");
        TrackViewModel m = opened();
        m.frameProperty().set(100);
        m.open(bad);
        assertThat(m.trackProperty().get()).isNull();
        assertThat(m.statusProperty().get()).contains("bad.csv").contains("line 3").doesNotContain("\n")
                .doesNotContain("Exception");
        m.normalizeProperty().set(true);
        m.open(bad);
        assertThat(m.trackProperty().get().size()).isEqualTo(2);
        assertThat(m.frameProperty().get()).as("the frame shown before, clamped to this track").isEqualTo(1);
        m.export(tmp.resolve("norm.csv"));
        assertThat(m.statusProperty().get()).startsWith("wrote");
    }
}
