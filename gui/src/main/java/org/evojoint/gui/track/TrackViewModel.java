package org.evojoint.gui.track;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;

import org.evojoint.correction.BatchCorrection;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Vec3;

import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.limb.MeshData;
import org.evojoint.gui.limb.Meshes;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;

/**
 * The track player's model, without the toolkit: opens an orientation track, corrects it with the workspace's net
 * ({@link Track}), plays it back on a timeline (play, pause, scrub, speed: {@link #advance} moves it by the time a
 * frame of the view took), offers the trails of the raw, exact and network-corrected limb as meshes, and exports
 * the corrected track exactly as {@code evojoint correct --in FILE --out OUT} writes it ({@link BatchCorrection},
 * the CLI's own path). File work runs on the workspace's background; properties change on the UI thread.
 */
public final class TrackViewModel {

    /** Frames per second at speed 1: a track has no clock of its own, and 30 is what animation exports use most. */
    public static final double FRAME_RATE = 30;
    /** Trails' width on the unit sphere. */
    static final double TRAIL_WIDTH = 0.007;

    /** The three limbs a track shows. */
    public enum Kind { RAW, EXACT, NETWORK }

    private final Workspace workspace;
    private final ReadOnlyObjectWrapper<Track> track = new ReadOnlyObjectWrapper<>(this, "track");
    private final IntegerProperty frame = new SimpleIntegerProperty(this, "frame", 0);
    private final ReadOnlyBooleanWrapper playing = new ReadOnlyBooleanWrapper(this, "playing", false);
    private final DoubleProperty speed = new SimpleDoubleProperty(this, "speed", 1);
    private final IntegerProperty trailLength = new SimpleIntegerProperty(this, "trailLength", 60);
    private final BooleanProperty normalize = new SimpleBooleanProperty(this, "normalize", false);
    private final ReadOnlyStringWrapper status = new ReadOnlyStringWrapper(this, "status",
            "open a track: a CSV with columns w,x,y,z, as evojoint correct --in reads");
    private Path opened;
    private double cursor; // the playback position in frames, fractional between two frames
    private boolean stepping;
    private int generation;

    public TrackViewModel(Workspace workspace) {
        this.workspace = workspace;
        frame.addListener((o, a, b) -> {
            Track t = track.get();
            int last = t == null ? 0 : t.size() - 1;
            if (b.intValue() < 0 || b.intValue() > last) {
                frame.set(Math.max(0, Math.min(last, b.intValue()))); // a frame the track has
                return;
            }
            if (!stepping) {
                cursor = b.intValue(); // scrubbed: play on from there
            }
        });
        workspace.netProperty().addListener((o, a, b) -> {
            if (opened != null) {
                open(opened); // the same track through the newly shown net
            }
        });
    }

    /** Reads and corrects {@code csv} with the workspace's net, on the background. */
    public void open(Path csv) {
        ShownNet net = workspace.netProperty().get();
        opened = csv;
        pause();
        if (net == null) {
            status.set("a track is corrected by a net: open a net file or select a member of a run first");
            return;
        }
        int run = ++generation;
        boolean norm = normalize.get();
        NetFile nf = net.net();
        status.set("correcting " + csv.getFileName() + " by " + net.label() + "...");
        workspace.background().execute(() -> {
            try {
                Track t = Track.read(csv, nf, net.sourceFile().map(Path::toString).orElse(net.label()), norm);
                workspace.ui().execute(() -> loaded(run, t, net.label()));
            } catch (RuntimeException e) {
                workspace.ui().execute(() -> failed(run, e));
            }
        });
    }

    private void loaded(int run, Track t, String netLabel) {
        if (run != generation) {
            return;
        }
        track.set(t);
        stepping = true;
        frame.set(Math.min(frame.get(), t.size() - 1));
        stepping = false;
        cursor = frame.get();
        status.set(String.format(Locale.ROOT, "%s: %d frames, %d invalid, corrected by %s",
                t.source().getFileName(), t.size(), t.invalidCount(), netLabel));
    }

    private void failed(int run, RuntimeException e) {
        if (run == generation) {
            track.set(null);
            status.set(ErrorMessages.of(e));
        }
    }

    /** Plays from the current frame, or from the start when at the end. */
    public void play() {
        Track t = track.get();
        if (t == null) {
            return;
        }
        if (frame.get() >= t.size() - 1) {
            frame.set(0);
        }
        playing.set(true);
    }

    public void pause() {
        playing.set(false);
    }

    /**
     * Moves the playback on by {@code seconds} of wall time at {@link #speed} times {@link #FRAME_RATE} frames per
     * second, stopping at the last frame; does nothing when paused.
     */
    public void advance(double seconds) {
        Track t = track.get();
        if (!playing.get() || t == null || !(seconds > 0)) {
            return;
        }
        cursor += seconds * FRAME_RATE * speed.get();
        int f = (int) Math.floor(cursor);
        if (f >= t.size() - 1) {
            f = t.size() - 1;
            playing.set(false);
        }
        stepping = true;
        frame.set(f);
        stepping = false;
    }

    /** The trail of {@code kind}: the endpoint's path over the last {@link #trailLengthProperty()} frames. */
    public List<Vec3> trail(Kind kind) {
        Track t = track.get();
        List<Vec3> out = new ArrayList<>();
        if (t == null) {
            return out;
        }
        for (int i = Math.max(0, frame.get() - trailLength.get()); i <= frame.get(); i++) {
            out.add(switch (kind) {
                case RAW -> t.rawEndpoint(i);
                case EXACT -> t.exactEndpoint(i);
                case NETWORK -> t.networkEndpoint(i);
            });
        }
        return out;
    }

    /** {@link #trail} as a tube in the colour {@code u} (round, so that it reads from any side); empty below 2 points. */
    public MeshData trailMesh(Kind kind, float u) {
        List<Vec3> line = trail(kind);
        if (line.size() < 2) {
            return MeshData.EMPTY;
        }
        // each kind a little further out, so that coinciding trails (exact = raw while valid) show the outer one
        double lift = 1 + 0.004 * (kind.ordinal() + 1);
        return new Meshes().tube(line.stream().map(v -> v.times(lift)).toList(), false, TRAIL_WIDTH / 2, 6, u).build();
    }

    /**
     * Writes the corrected track to {@code out} on the background, through {@link BatchCorrection#run} as
     * {@code correct --in} does (same net, same normalisation), so the file is the CLI's byte for byte.
     */
    public void export(Path out) {
        Track t = track.get();
        if (t == null) {
            status.set("open a track first");
            return;
        }
        status.set("writing " + out.getFileName() + "...");
        workspace.background().execute(() -> {
            try {
                BatchCorrection.Summary s = BatchCorrection.run(t.net(), t.netName(), t.source(), out,
                        t.normalize());
                String line = String.format(Locale.ROOT, "wrote %s: %d orientations, %d invalid; network against"
                        + " exact: mean %.4f deg, largest %.4f deg", out, s.rows(), s.invalid(), s.meanAngleDeg(),
                        s.maxAngleDeg());
                workspace.ui().execute(() -> status.set(s.warning() == null ? line : line + "; " + s.warning()));
            } catch (RuntimeException e) {
                workspace.ui().execute(() -> status.set(ErrorMessages.of(e)));
            }
        });
    }

    public ReadOnlyObjectProperty<Track> trackProperty() {
        return track.getReadOnlyProperty();
    }

    /** The frame shown, from 0 to the track's size minus 1 (other values are clamped to that); set it to scrub. */
    public IntegerProperty frameProperty() {
        return frame;
    }

    public ReadOnlyBooleanProperty playingProperty() {
        return playing.getReadOnlyProperty();
    }

    /** Playback speed, a factor of {@link #FRAME_RATE}. */
    public DoubleProperty speedProperty() {
        return speed;
    }

    /** How many frames back the trails reach. */
    public IntegerProperty trailLengthProperty() {
        return trailLength;
    }

    /** Whether quaternions off unit length are normalised rather than refused (correct --normalize). */
    public BooleanProperty normalizeProperty() {
        return normalize;
    }

    /** What happened last, in one line. */
    public ReadOnlyStringProperty statusProperty() {
        return status.getReadOnlyProperty();
    }
}
