package org.evojoint.gui.track;

import java.io.File;
import java.nio.file.Path;
import java.util.Locale;

import javafx.animation.AnimationTimer;
import javafx.application.ConditionalFeature;
import javafx.application.Platform;
import javafx.beans.binding.Bindings;
import javafx.geometry.Insets;
import javafx.geometry.Pos;
import javafx.scene.Node;
import javafx.scene.chart.LineChart;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.Label;
import javafx.scene.control.Slider;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.StackPane;
import javafx.scene.layout.VBox;
import javafx.stage.FileChooser;
import javafx.util.StringConverter;

import org.evojoint.correction.CorrectionComparison;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

import org.evojoint.gui.limb.MeshData;
import org.evojoint.gui.limb.Palette;
import org.evojoint.gui.limb.PatternMeshes;
import org.evojoint.gui.limb.SceneColors;
import org.evojoint.gui.limb.SphereView;
import org.evojoint.gui.workspace.Workspace;

/**
 * Plays an orientation track back in 3D: the raw, exactly corrected and network-corrected limb with a trail of
 * each, a timeline (play, pause, scrub, speed), a chart of the exact correction's angle and the network's error
 * over the frames with a cursor at the current one, and export of the corrected track as {@code correct --in}
 * writes it. Binds to a {@link TrackViewModel}; without 3D support the scene is replaced by a message and the
 * rest works.
 */
public final class TrackPane {

    private static final double LIMB_RADIUS = 0.018;
    /** The trails' colours, one per {@link TrackViewModel.Kind}. */
    private static final Palette TRAILS = Palette.of(SceneColors.RAW, SceneColors.EXACT, SceneColors.NETWORK);
    private static final Palette BOUNDARY = Palette.of(SceneColors.BOUNDARY);
    /** Frames drawn per chart series at most: a long track is thinned evenly (the cursor still finds any frame). */
    static final int CHART_POINTS = 1500;

    private final TrackViewModel model;
    private final BorderPane root = new BorderPane();
    private final SphereView sphere;
    private final XYChart.Series<Number, Number> correction = new XYChart.Series<>();
    private final XYChart.Series<Number, Number> error = new XYChart.Series<>();
    private final XYChart.Series<Number, Number> cursor = new XYChart.Series<>();
    private final Label frameInfo = label("frame-info");
    private final Label status = label("track-status");

    public TrackPane(Workspace workspace) {
        this(new TrackViewModel(workspace));
    }

    public TrackPane(TrackViewModel model) {
        this.model = model;
        root.setId("track-pane");
        if (Platform.isSupported(ConditionalFeature.SCENE3D)) {
            sphere = new SphereView(560, 420);
            StackPane centre = new StackPane(sphere.subScene());
            centre.setMinSize(200, 200);
            sphere.subScene().widthProperty().bind(centre.widthProperty());
            sphere.subScene().heightProperty().bind(centre.heightProperty());
            root.setCenter(centre);
        } else {
            sphere = null;
            Label l = label("no-3d");
            l.setText("This machine's graphics offer no 3D (JavaFX reports SCENE3D unsupported), so the limb cannot"
                    + " be drawn; the timeline, the chart and the export still work. On Linux without a GPU, start"
                    + " with -Dprism.forceGPU=true to use Mesa's software 3D.");
            l.setMaxWidth(460);
            StackPane p = new StackPane(l);
            p.setPadding(new Insets(20));
            root.setCenter(p);
        }
        root.setRight(side());
        root.setBottom(timeline());
        model.trackProperty().addListener((o, a, b) -> trackChanged());
        model.frameProperty().addListener((o, a, b) -> frameChanged());
        model.trailLengthProperty().addListener((o, a, b) -> frameChanged());
        status.textProperty().bind(model.statusProperty());
        // runs only while playing: an idle timer would wake the toolkit every frame for nothing
        AnimationTimer timer = new AnimationTimer() {
            private long last = -1;

            @Override
            public void handle(long now) {
                if (last >= 0) {
                    model.advance((now - last) / 1e9);
                }
                last = now;
            }

            @Override
            public void stop() {
                super.stop();
                last = -1;
            }
        };
        model.playingProperty().addListener((o, a, b) -> {
            if (b) {
                timer.start();
            } else {
                timer.stop();
            }
        });
        trackChanged();
    }

    public Node node() {
        return root;
    }

    public TrackViewModel model() {
        return model;
    }

    /** The 3D scene, or null without 3D support. */
    public SphereView sphere() {
        return sphere;
    }

    /** The chart's series: the exact correction's angle, the network's error and the cursor, in that order. */
    public XYChart.Series<Number, Number> series(int i) {
        return i == 0 ? correction : i == 1 ? error : cursor;
    }

    private Node side() {
        Button open = new Button("Open track...");
        open.setId("open-track");
        open.setOnAction(e -> {
            FileChooser fc = new FileChooser();
            fc.setTitle("Open an orientation track (CSV with w,x,y,z)");
            fc.getExtensionFilters().add(new FileChooser.ExtensionFilter("CSV", "*.csv"));
            File f = fc.showOpenDialog(root.getScene().getWindow());
            if (f != null) {
                model.open(f.toPath());
            }
        });
        CheckBox normalize = new CheckBox("Normalise off-unit quaternions");
        normalize.selectedProperty().bindBidirectional(model.normalizeProperty());
        Button export = new Button("Export corrected track...");
        export.setId("export-track");
        export.disableProperty().bind(model.trackProperty().isNull());
        export.setOnAction(e -> {
            FileChooser fc = new FileChooser();
            fc.setTitle("Export the corrected track (as evojoint correct --in writes it)");
            Track t = model.trackProperty().get();
            String name = t.source().getFileName().toString().replaceFirst("\\.csv$", "");
            fc.setInitialFileName(name + "-corrected.csv");
            File f = fc.showSaveDialog(root.getScene().getWindow());
            if (f != null) {
                model.export(f.toPath());
            }
        });
        Label key = label("track-key");
        key.setText("grey: as recorded; green: exactly corrected; orange: corrected by the net. Trails show the"
                + " last frames of each.");
        VBox box = new VBox(8, open, normalize, export, frameInfo, key, status);
        box.setPadding(new Insets(10));
        box.setPrefWidth(290);
        return box;
    }

    private Node timeline() {
        Button play = new Button("Play");
        play.setId("play");
        play.textProperty().bind(Bindings.when(model.playingProperty()).then("Pause")
                .otherwise("Play"));
        play.setOnAction(e -> {
            if (model.playingProperty().get()) {
                model.pause();
            } else {
                model.play();
            }
        });
        play.disableProperty().bind(model.trackProperty().isNull());
        Slider scrub = new Slider(0, 1, 0);
        scrub.setId("scrub");
        scrub.setBlockIncrement(1);
        scrub.setMajorTickUnit(1);
        scrub.setSnapToTicks(true);
        HBox.setHgrow(scrub, Priority.ALWAYS);
        scrub.valueProperty().addListener((o, a, b) -> {
            if (Math.round(b.doubleValue()) != model.frameProperty().get()) {
                model.frameProperty().set((int) Math.round(b.doubleValue()));
            }
        });
        model.frameProperty().addListener((o, a, b) -> scrub.setValue(b.intValue()));
        model.trackProperty().addListener((o, a, b) -> scrub.setMax(b == null ? 1 : Math.max(0, b.size() - 1)));
        scrub.disableProperty().bind(model.trackProperty().isNull());
        ChoiceBox<Double> speed = new ChoiceBox<>();
        speed.setId("speed");
        speed.getItems().setAll(0.1, 0.25, 0.5, 1.0, 2.0, 4.0);
        speed.setValue(1.0);
        speed.setConverter(new StringConverter<>() {
            @Override
            public String toString(Double d) {
                return d == null ? "" : "x" + (d == Math.rint(d) ? Integer.toString(d.intValue()) : d.toString());
            }

            @Override
            public Double fromString(String s) {
                return Double.valueOf(s.substring(1));
            }
        });
        speed.valueProperty().addListener((o, a, b) -> model.speedProperty().set(b));
        HBox controls = new HBox(8, play, scrub, new Label("speed"), speed);
        controls.setAlignment(Pos.CENTER_LEFT);
        NumberAxis x = new NumberAxis();
        x.setLabel("frame");
        x.setForceZeroInRange(false);
        NumberAxis y = new NumberAxis();
        y.setLabel("degrees");
        LineChart<Number, Number> chart = new LineChart<>(x, y);
        chart.setId("track-chart");
        chart.setCreateSymbols(false);
        chart.setAnimated(false);
        // the series in the limbs' colours: exact green, network orange, the cursor grey
        chart.setStyle(String.format("CHART_COLOR_1: #%06x; CHART_COLOR_2: #%06x; CHART_COLOR_3: #%06x;",
                SceneColors.EXACT, SceneColors.NETWORK, 0x8a8a8a));
        chart.setPrefHeight(200);
        chart.setMinHeight(160);
        correction.setName("exact correction (angle)");
        error.setName("network error (angle to exact)");
        cursor.setName("current frame");
        chart.getData().addAll(correction, error, cursor);
        VBox box = new VBox(4, controls, chart);
        box.setPadding(new Insets(6, 10, 6, 10));
        return box;
    }

    private void trackChanged() {
        Track t = model.trackProperty().get();
        correction.getData().clear();
        error.getData().clear();
        if (t != null) {
            int step = Math.max(1, (t.size() + CHART_POINTS - 1) / CHART_POINTS);
            for (int i = 0; i < t.size(); i += step) {
                correction.getData().add(new XYChart.Data<>(i, t.correctionDeg(i)));
                error.getData().add(new XYChart.Data<>(i, t.networkErrorDeg(i)));
            }
            if (sphere != null) {
                Vec3 mean = Vec3.ZERO;
                for (int i = 0; i < t.size(); i++) {
                    mean = mean.plus(t.rawEndpoint(i));
                }
                sphere.lookFrom(mean); // the side of the sphere the track keeps to
                sphere.setLayer("boundary", PatternMeshes.boundary(t.joint().constraint()),
                        BOUNDARY, false);
            }
        }
        frameChanged();
    }

    private void frameChanged() {
        Track t = model.trackProperty().get();
        int f = model.frameProperty().get();
        cursor.getData().clear();
        if (t == null) {
            frameInfo.setText("");
            showLimbs(null, 0);
            return;
        }
        double top = 1;
        for (XYChart.Data<Number, Number> d : correction.getData()) {
            top = Math.max(top, d.getYValue().doubleValue());
        }
        for (XYChart.Data<Number, Number> d : error.getData()) {
            top = Math.max(top, d.getYValue().doubleValue());
        }
        cursor.getData().add(new XYChart.Data<>(f, 0));
        cursor.getData().add(new XYChart.Data<>(f, top));
        CorrectionComparison c = t.frame(f);
        Quaternion q = c.input();
        frameInfo.setText(String.format(Locale.ROOT, "frame %d of %d%nq = (%.4f, %.4f, %.4f, %.4f)%n%s%n"
                + "network vs exact: %.3f deg apart", f, t.size() - 1, q.w(), q.x(), q.y(), q.z(),
                c.exact().valid() ? "valid" : String.format(Locale.ROOT, "invalid: corrected by %.2f deg",
                        t.correctionDeg(f)), c.angleDeg()));
        showLimbs(t, f);
    }

    private void showLimbs(Track t, int f) {
        if (sphere == null) {
            return;
        }
        sphere.setLimb("raw", t == null ? null : t.rawEndpoint(f), SceneColors.RAW, LIMB_RADIUS);
        sphere.setLimb("exact", t == null ? null : t.exactEndpoint(f), SceneColors.EXACT, LIMB_RADIUS * 0.8);
        sphere.setLimb("net", t == null ? null : t.networkEndpoint(f), SceneColors.NETWORK, LIMB_RADIUS * 0.6);
        for (TrackViewModel.Kind k : TrackViewModel.Kind.values()) {
            sphere.setLayer("trail-" + k.name().toLowerCase(Locale.ROOT), t == null
                    ? MeshData.EMPTY : model.trailMesh(k, TRAILS.u(k.ordinal())), TRAILS, false);
        }
    }

    private static Label label(String id) {
        Label l = new Label();
        l.setId(id);
        l.setWrapText(true);
        l.setMaxWidth(270);
        return l;
    }
}
