package org.evojoint.gui.limb;

import java.util.Arrays;
import java.util.stream.IntStream;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.constraint.Joint;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;

/**
 * The 3D limb view's model, without the toolkit: follows the workspace's net and dataset, evaluates the test
 * patterns through the net on the background ({@link LimbScene}), and offers the view its meshes
 * ({@link PatternMeshes}) and the live correction of the posed limb ({@link LimbReadout}).
 *
 * <p>The limb is posed by its endpoint (dragged on the sphere) and its twist about the rest direction (a slider):
 * {@link #dragTo(Vec3)} and {@link #twistDegProperty()}; the orientation is
 * {@link SphereGeometry#orientation}. Properties change on the UI thread only.
 */
public final class LimbViewModel {

    private final Workspace workspace;
    private final ReadOnlyObjectWrapper<LimbScene> scene = new ReadOnlyObjectWrapper<>(this, "scene");
    private final ReadOnlyStringWrapper status = new ReadOnlyStringWrapper(this, "status", "");
    private final BooleanProperty showTest = new SimpleBooleanProperty(this, "showTest", true);
    private final BooleanProperty logScale = new SimpleBooleanProperty(this, "logScale", true);
    private final BooleanProperty showTraining = new SimpleBooleanProperty(this, "showTraining", false);
    private final BooleanProperty showValidation = new SimpleBooleanProperty(this, "showValidation", false);
    private final ObjectProperty<ArcSelection> arcs = new SimpleObjectProperty<>(this, "arcs", ArcSelection.WORST);
    private final IntegerProperty worstCount = new SimpleIntegerProperty(this, "worstCount", 25);
    private final IntegerProperty picked = new SimpleIntegerProperty(this, "picked", -1);
    private final ObjectProperty<Quaternion> orientation = new SimpleObjectProperty<>(this, "orientation",
            Quaternion.IDENTITY);
    private final DoubleProperty twistDeg = new SimpleDoubleProperty(this, "twistDeg", 0);
    private final ReadOnlyObjectWrapper<LimbReadout> readout = new ReadOnlyObjectWrapper<>(this, "readout");
    private final ReadOnlyObjectWrapper<MeshData> testMesh = mesh("testMesh");
    private final ReadOnlyObjectWrapper<MeshData> trainingMesh = mesh("trainingMesh");
    private final ReadOnlyObjectWrapper<MeshData> validationMesh = mesh("validationMesh");
    private final ReadOnlyObjectWrapper<MeshData> arcMesh = mesh("arcMesh");
    private final ReadOnlyObjectWrapper<MeshData> boundaryMesh = mesh("boundaryMesh");
    private NetworkCorrector corrector;
    private int generation;
    private boolean posing;

    /** A model of the workspace's net and dataset, evaluated on its background. */
    public LimbViewModel(Workspace workspace) {
        this.workspace = workspace;
        workspace.netProperty().addListener((o, a, b) -> refresh());
        workspace.datasetProperty().addListener((o, a, b) -> refresh());
        showTest.addListener((o, a, b) -> rebuildPatterns());
        logScale.addListener((o, a, b) -> rebuildPatterns());
        showTraining.addListener((o, a, b) -> rebuildPatterns());
        showValidation.addListener((o, a, b) -> rebuildPatterns());
        arcs.addListener((o, a, b) -> rebuildArcs());
        worstCount.addListener((o, a, b) -> rebuildArcs());
        picked.addListener((o, a, b) -> rebuildArcs());
        orientation.addListener((o, a, b) -> updateReadout());
        twistDeg.addListener((o, a, b) -> {
            if (!posing) {
                pose(readout.get() != null ? readout.get().endpoint() : restDirection(), b.doubleValue());
            }
        });
        refresh();
    }

    private static ReadOnlyObjectWrapper<MeshData> mesh(String name) {
        return new ReadOnlyObjectWrapper<>(null, name, MeshData.EMPTY);
    }

    /** Re-evaluates the scene for the workspace's current net and dataset, on the background. */
    public void refresh() {
        ShownNet net = workspace.netProperty().get();
        ShownDataset data = workspace.datasetProperty().get();
        int run = ++generation;
        if (net == null && data == null) {
            apply(run, null, null, "open a net or a sample to see its constraint and patterns");
            return;
        }
        String label = net != null ? net.label() + (data != null ? " on " + data.label() : "") : data.label();
        int patterns = data != null ? data.dataset().test().size() : 0;
        status.set(patterns > 0 && net != null ? "correcting " + patterns + " test patterns..." : "");
        NetFile nf = net != null ? net.net() : null;
        workspace.background().execute(() -> {
            try {
                LimbScene s = LimbScene.of(nf, data != null ? data.dataset() : null,
                        data != null ? data.joint() : null, label);
                NetworkCorrector c = nf != null ? new NetworkCorrector(nf) : null;
                workspace.ui().execute(() -> apply(run, s, c, ""));
            } catch (RuntimeException e) {
                workspace.ui().execute(() -> apply(run, null, null, ErrorMessages.of(e)));
            }
        });
    }

    private void apply(int run, LimbScene s, NetworkCorrector c, String message) {
        if (run != generation) {
            return; // a newer net or dataset arrived while this one was evaluated
        }
        corrector = c;
        picked.set(-1);
        scene.set(s);
        status.set(!message.isEmpty() || s == null ? message : s.testSummary());
        boundaryMesh.set(s == null ? MeshData.EMPTY : PatternMeshes.boundary(s));
        rebuildPatterns();
        rebuildArcs();
        updateReadout();
    }

    private void rebuildPatterns() {
        LimbScene s = scene.get();
        testMesh.set(s != null && showTest.get() ? PatternMeshes.testPatterns(s, logScale.get()) : MeshData.EMPTY);
        trainingMesh.set(s != null && showTraining.get() ? PatternMeshes.trainingPatterns(s) : MeshData.EMPTY);
        validationMesh.set(s != null && showValidation.get() ? PatternMeshes.validationPatterns(s) : MeshData.EMPTY);
    }

    private void rebuildArcs() {
        LimbScene s = scene.get();
        arcMesh.set(s == null ? MeshData.EMPTY : PatternMeshes.arcs(s, arcPatterns()));
    }

    /** The test patterns whose correction arcs are drawn under the current selection. */
    public int[] arcPatterns() {
        LimbScene s = scene.get();
        if (s == null) {
            return new int[0];
        }
        return switch (arcs.get()) {
            case NONE -> new int[0];
            case ALL -> IntStream.range(0, s.testCount()).filter(i -> !s.valid(i)).toArray();
            case WORST -> Arrays.copyOf(s.byDecreasingError(), Math.min(Math.max(0, worstCount.get()), s.testCount()));
            case PICKED -> picked.get() >= 0 && picked.get() < s.testCount() ? new int[] {picked.get()} : new int[0];
        };
    }

    /** Picks the test pattern drawn by face {@code face} of the test mesh, and shows its arcs. */
    public void pickFace(int face) {
        LimbScene s = scene.get();
        int i = face / Meshes.OCTAHEDRON_FACES;
        if (s != null && face >= 0 && i < s.testCount()) {
            picked.set(i);
            arcs.set(ArcSelection.PICKED);
        }
    }

    /** Poses the limb with its endpoint at the direction {@code towards} (normalised), keeping the twist. */
    public void dragTo(Vec3 towards) {
        if (towards.isFinite() && towards.norm() > 0) {
            pose(towards.normalize(), twistDeg.get());
        }
    }

    /** Poses the limb back at rest (the identity orientation) without twist. */
    public void resetLimb() {
        posing = true;
        twistDeg.set(0);
        posing = false;
        orientation.set(Quaternion.IDENTITY);
    }

    private void pose(Vec3 endpoint, double twist) {
        Quaternion q = SphereGeometry.orientation(restDirection(), endpoint, Math.toRadians(twist));
        posing = true;
        twistDeg.set(twist);
        posing = false;
        orientation.set(q);
    }

    /** The limb's rest direction: the shown joint's, or Y before there is one. */
    public Vec3 restDirection() {
        Joint j = joint();
        return j != null ? j.limb().restDirection() : Vec3.Y;
    }

    private Joint joint() {
        LimbScene s = scene.get();
        return s != null ? s.joint() : null;
    }

    private void updateReadout() {
        Joint j = joint();
        if (j == null) {
            readout.set(null);
            return;
        }
        Quaternion q = orientation.get().normalize();
        readout.set(new LimbReadout(q, j.endpoint(q), j.correct(q), corrector != null ? corrector.compare(q) : null));
    }

    public ReadOnlyObjectProperty<LimbScene> sceneProperty() {
        return scene.getReadOnlyProperty();
    }

    /** What is being done, or the last error, in one line; empty when all is shown. */
    public ReadOnlyStringProperty statusProperty() {
        return status.getReadOnlyProperty();
    }

    public BooleanProperty showTestProperty() {
        return showTest;
    }

    /** Whether errors are coloured on a logarithmic scale (the default) rather than a linear one. */
    public BooleanProperty logScaleProperty() {
        return logScale;
    }

    public BooleanProperty showTrainingProperty() {
        return showTraining;
    }

    public BooleanProperty showValidationProperty() {
        return showValidation;
    }

    public ObjectProperty<ArcSelection> arcsProperty() {
        return arcs;
    }

    /** How many of the worst patterns {@link ArcSelection#WORST} draws. */
    public IntegerProperty worstCountProperty() {
        return worstCount;
    }

    /** The picked test pattern, or -1. */
    public IntegerProperty pickedProperty() {
        return picked;
    }

    /** The posed orientation of the limb. */
    public ObjectProperty<Quaternion> orientationProperty() {
        return orientation;
    }

    /** The posed limb's twist about its rest direction, in degrees. */
    public DoubleProperty twistDegProperty() {
        return twistDeg;
    }

    /** The posed limb corrected exactly and by the net; null before there is a joint. */
    public ReadOnlyObjectProperty<LimbReadout> readoutProperty() {
        return readout.getReadOnlyProperty();
    }

    public ReadOnlyObjectProperty<MeshData> testMeshProperty() {
        return testMesh.getReadOnlyProperty();
    }

    public ReadOnlyObjectProperty<MeshData> trainingMeshProperty() {
        return trainingMesh.getReadOnlyProperty();
    }

    public ReadOnlyObjectProperty<MeshData> validationMeshProperty() {
        return validationMesh.getReadOnlyProperty();
    }

    public ReadOnlyObjectProperty<MeshData> arcMeshProperty() {
        return arcMesh.getReadOnlyProperty();
    }

    public ReadOnlyObjectProperty<MeshData> boundaryMeshProperty() {
        return boundaryMesh.getReadOnlyProperty();
    }
}
