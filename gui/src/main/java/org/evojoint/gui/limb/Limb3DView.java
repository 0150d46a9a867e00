package org.evojoint.gui.limb;

import java.util.Locale;

import javafx.application.ConditionalFeature;
import javafx.application.Platform;
import javafx.beans.binding.Bindings;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.geometry.Insets;
import javafx.geometry.Pos;
import javafx.scene.Node;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.Label;
import javafx.scene.control.ScrollPane;
import javafx.scene.control.Separator;
import javafx.scene.control.Slider;
import javafx.scene.control.Spinner;
import javafx.scene.control.ToggleButton;
import javafx.scene.image.ImageView;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Pane;
import javafx.scene.layout.Priority;
import javafx.scene.layout.Region;
import javafx.scene.layout.StackPane;
import javafx.scene.layout.VBox;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

import org.evojoint.gui.workspace.Workspace;

/**
 * The 3D limb view (the paper's Figs. 6 to 8 and 12): the constraint boundary on the unit sphere, the test
 * patterns coloured by the network's error with a legend, training ('x') and validation ('+') patterns on demand,
 * correction arcs, and a limb that can be dragged to any orientation with its exact and network corrections shown
 * live. Binds to a {@link LimbViewModel}; where the machine has no 3D support it shows a message instead.
 */
public final class Limb3DView {

    static final String TEST = "test", TRAINING = "training", VALIDATION = "validation", ARCS = "arcs",
            BOUNDARY = "boundary";
    private static final double LIMB_RADIUS = 0.018;

    private final LimbViewModel model;
    private final BorderPane root = new BorderPane();
    private final SphereView sphere;

    public Limb3DView(Workspace workspace) {
        this(new LimbViewModel(workspace));
    }

    public Limb3DView(LimbViewModel model) {
        this.model = model;
        root.setId("limb-view");
        if (Platform.isSupported(ConditionalFeature.SCENE3D)) {
            sphere = new SphereView(640, 560);
            StackPane centre = new StackPane(sphere.subScene(), legend());
            StackPane.setAlignment(centre.getChildren().get(1), Pos.BOTTOM_LEFT);
            centre.setMinSize(200, 200);
            sphere.subScene().widthProperty().bind(centre.widthProperty());
            sphere.subScene().heightProperty().bind(centre.heightProperty());
            root.setCenter(centre);
            bindScene();
        } else {
            sphere = null;
            root.setCenter(unsupported());
        }
        root.setRight(controls());
    }

    /** What a machine without 3D support shows where the scene would be. */
    static Node unsupported() {
        Label l = new Label("This machine's graphics offer no 3D (JavaFX reports SCENE3D unsupported), so the limb"
                + " cannot be drawn. The numbers beside still work. On Linux without a GPU, start with"
                + " -Dprism.forceGPU=true to use Mesa's software 3D.");
        l.setId("no-3d");
        l.setWrapText(true);
        l.setMaxWidth(420);
        StackPane p = new StackPane(l);
        p.setPadding(new Insets(20));
        return p;
    }

    public Node node() {
        return root;
    }

    public LimbViewModel model() {
        return model;
    }

    /** The 3D scene, or null where 3D is unsupported. */
    public SphereView sphere() {
        return sphere;
    }

    private void bindScene() {
        layer(TEST, model.testMeshProperty(), PatternMeshes.ERROR_PALETTE, true);
        layer(TRAINING, model.trainingMeshProperty(), Palette.of(SceneColors.TRAINING), false);
        layer(VALIDATION, model.validationMeshProperty(), Palette.of(SceneColors.VALIDATION), false);
        layer(ARCS, model.arcMeshProperty(), PatternMeshes.ARC_PALETTE, false);
        layer(BOUNDARY, model.boundaryMeshProperty(), Palette.of(SceneColors.BOUNDARY), false);
        model.readoutProperty().addListener((o, a, b) -> showLimbs());
        sphere.setOnLimbDrag(model::dragTo);
        sphere.setOnPick(hit -> {
            if (TEST.equals(hit[0])) {
                model.pickFace(Integer.parseInt(hit[1]));
            }
        });
        showLimbs();
    }

    /** Shows the mesh of {@code p} as the layer {@code name}, again whenever it changes (and only that layer). */
    private void layer(String name, ReadOnlyObjectProperty<MeshData> p, Palette palette, boolean pickable) {
        p.addListener((o, a, b) -> sphere.setLayer(name, b, palette, pickable));
        sphere.setLayer(name, p.get(), palette, pickable);
    }

    private void showLimbs() {
        LimbReadout r = model.readoutProperty().get();
        Vec3 axis = model.restDirection();
        sphere.setLimb("limb", r == null ? null : r.endpoint(), SceneColors.RAW, LIMB_RADIUS);
        boolean moved = r != null && !r.exact().valid();
        sphere.setLimb("limb-exact", moved ? r.exactEndpoint(axis) : null, SceneColors.EXACT, LIMB_RADIUS * 0.8);
        sphere.setLimb("limb-net", r != null && r.hasNet() ? r.networkEndpoint(axis) : null, SceneColors.NETWORK,
                LIMB_RADIUS * 0.6);
    }

    private Node legend() {
        ImageView bar = new ImageView(SphereView.image(Palette.errorRamp()));
        bar.setFitWidth(180);
        bar.setFitHeight(12);
        bar.setPreserveRatio(false);
        Label min = new Label(), max = new Label(), title = new Label();
        min.setId("legend-min");
        max.setId("legend-max");
        Runnable update = () -> {
            LimbScene s = model.sceneProperty().get();
            boolean rated = s != null && s.hasNet() && s.testCount() > 0;
            title.setText(rated ? "network error (endpoint distance), test patterns"
                    : s != null && s.testCount() > 0 ? "test patterns (grey: no net to rate them)" : "");
            boolean log = model.logScaleProperty().get();
            title.setText(rated ? "network error (endpoint distance), " + (log ? "log" : "linear") + " scale" : title.getText());
            min.setText(rated ? String.format(Locale.ROOT, "%.2g", log ? Math.max(s.minError(), Palette.LOG_FLOOR)
                    : s.minError()) : "");
            max.setText(rated ? String.format(Locale.ROOT, "%.2g", s.maxError()) : "");
            bar.setVisible(rated);
        };
        model.sceneProperty().addListener((o, a, b) -> update.run());
        model.logScaleProperty().addListener((o, a, b) -> update.run());
        update.run();
        Pane gap = new Pane();
        HBox.setHgrow(gap, Priority.ALWAYS);
        HBox scale = new HBox(4, min, gap, max);
        scale.setMaxWidth(180);
        Label key = new Label("limb: grey as posed, green exactly corrected, orange by the net;"
                + " arcs: dashed green ideal, solid orange net");
        key.setWrapText(true);
        key.setMaxWidth(330);
        VBox box = new VBox(3, title, bar, scale, key);
        box.setId("legend");
        box.setMaxSize(350, Region.USE_PREF_SIZE);
        box.setPadding(new Insets(8));
        box.setStyle("-fx-background-color: rgba(255,255,255,0.85); -fx-background-radius: 4;");
        StackPane.setMargin(box, new Insets(10));
        box.setMouseTransparent(true);
        return box;
    }

    private Node controls() {
        CheckBox test = check("Test patterns", "show-test", model.showTestProperty());
        CheckBox log = check("Logarithmic error scale", "log-scale", model.logScaleProperty());
        CheckBox training = check("Training patterns (x)", "show-training", model.showTrainingProperty());
        CheckBox validation = check("Validation patterns (+)", "show-validation", model.showValidationProperty());
        ChoiceBox<ArcSelection> arcs = new ChoiceBox<>();
        arcs.getItems().setAll(ArcSelection.values());
        arcs.valueProperty().bindBidirectional(model.arcsProperty());
        arcs.setId("arcs");
        Spinner<Integer> worst = new Spinner<>(1, 5000, model.worstCountProperty().get(), 5);
        worst.setEditable(true);
        worst.setPrefWidth(90);
        worst.valueProperty().addListener((o, a, b) -> model.worstCountProperty().set(b));
        model.worstCountProperty().addListener((o, a, b) -> worst.getValueFactory().setValue(b.intValue()));
        worst.disableProperty().bind(model.arcsProperty().isNotEqualTo(ArcSelection.WORST));
        Label picked = new Label();
        picked.textProperty().bind(Bindings.createStringBinding(() ->
                model.pickedProperty().get() < 0 ? "click a test pattern to pick it"
                        : "picked test pattern " + model.pickedProperty().get(), model.pickedProperty()));
        ToggleButton dragMode = new ToggleButton("Drag limb");
        dragMode.setId("drag-limb");
        dragMode.selectedProperty().addListener((o, a, b) -> {
            if (sphere != null) {
                sphere.setLimbMode(b);
            }
        });
        Slider twist = new Slider(-180, 180, 0);
        twist.setId("twist");
        twist.setShowTickMarks(true);
        twist.setMajorTickUnit(90);
        twist.valueProperty().bindBidirectional(model.twistDegProperty());
        Label twistValue = new Label();
        twistValue.textProperty().bind(model.twistDegProperty().asString(Locale.ROOT, "twist %.0f deg"));
        Button resetView = new Button("Reset view");
        resetView.setOnAction(e -> {
            if (sphere != null) {
                sphere.resetView();
            }
        });
        Button resetLimb = new Button("Limb at rest");
        resetLimb.setOnAction(e -> model.resetLimb());
        Label orientation = wrapping("orientation");
        Label verdict = wrapping("verdict");
        Label difference = wrapping("difference");
        model.readoutProperty().addListener((o, a, b) -> readout(b, orientation, verdict, difference));
        readout(model.readoutProperty().get(), orientation, verdict, difference);
        Label status = wrapping("limb-status");
        status.textProperty().bind(model.statusProperty());
        Label source = wrapping("limb-source");
        model.sceneProperty().addListener((o, a, b) -> source.setText(b == null ? "" : b.label()));
        source.setText(model.sceneProperty().get() == null ? "" : model.sceneProperty().get().label());
        Label help = wrapping("limb-help");
        help.setText("Drag: orbit. Right/middle or shift-drag: pan. Wheel: zoom. Ctrl-drag (or Drag limb): pose the"
                + " limb's endpoint on the sphere.");
        VBox box = new VBox(6, source, status, new Separator(), test, log, training, validation, new Label("Arcs for"),
                new HBox(6, arcs, worst), picked, new Separator(), new HBox(6, dragMode, resetLimb), twistValue, twist,
                orientation, verdict, difference, new Separator(), resetView, help);
        box.setPadding(new Insets(10));
        box.setPrefWidth(300);
        ScrollPane scroll = new ScrollPane(box);
        scroll.setFitToWidth(true);
        scroll.setHbarPolicy(ScrollPane.ScrollBarPolicy.NEVER);
        scroll.setPrefWidth(318);
        return scroll;
    }

    private static void readout(LimbReadout r, Label orientation, Label verdict, Label difference) {
        if (r == null) {
            orientation.setText("");
            verdict.setText("");
            difference.setText("");
            return;
        }
        Quaternion q = r.orientation();
        orientation.setText(String.format(Locale.ROOT, "q = (%.4f, %.4f, %.4f, %.4f)", q.w(), q.x(), q.y(), q.z()));
        verdict.setText(r.verdict());
        difference.setText(r.difference());
    }

    private static CheckBox check(String text, String id, BooleanProperty p) {
        CheckBox c = new CheckBox(text);
        c.setId(id);
        c.selectedProperty().bindBidirectional(p);
        return c;
    }

    private static Label wrapping(String id) {
        Label l = new Label();
        l.setId(id);
        l.setWrapText(true);
        l.setMaxWidth(280);
        return l;
    }
}
