package org.evojoint.gui.setup.view;

import java.util.TreeMap;

import javafx.collections.MapChangeListener;
import javafx.geometry.Insets;
import javafx.geometry.Orientation;
import javafx.scene.Node;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.ScrollPane;
import javafx.scene.control.SplitPane;
import javafx.scene.control.TitledPane;
import javafx.scene.control.Tooltip;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.Region;
import javafx.scene.layout.VBox;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.setup.SpherePreviewViewModel;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.gui.workspace.Workspace;

/**
 * The setup view: the workspace's configuration as a form of every key (run and limb, constraint, dataset,
 * evolution, training), each field with the CLI's message for its key, a summary line of all of them, and a live
 * preview of the constraint on the sphere in which clicks add polygon vertices. The window disables Start with
 * {@code workspace.setup().validProperty()}.
 */
public final class SetupPane {

    private final SetupViewModel model;
    private final SpherePreviewViewModel preview;
    private final ConstraintEditor constraint;
    private final BorderPane root = new BorderPane();
    private final Label summary = new Label();

    public SetupPane(Workspace workspace) {
        this.model = workspace.setup();
        this.preview = new SpherePreviewViewModel(model);
        this.constraint = new ConstraintEditor(model);
        root.setId("setup-pane");
        root.getStylesheets().add(SetupPane.class.getResource("setup.css").toExternalForm());

        VBox sections = new VBox(6, SetupSections.general(model), constraint.pane(), SetupSections.dataset(model),
                SetupSections.evolution(model), SetupSections.training(model));
        sections.setPadding(new Insets(6));
        sections.getChildren().forEach(n -> ((TitledPane) n).setAnimated(false));
        ScrollPane form = new ScrollPane(sections);
        form.setId("setup-form");
        form.setFitToWidth(true);
        form.setHbarPolicy(ScrollPane.ScrollBarPolicy.NEVER);
        form.setMinWidth(420);

        SplitPane split = new SplitPane(form, previewPane());
        split.setOrientation(Orientation.HORIZONTAL);
        split.setDividerPositions(0.55);
        SplitPane.setResizableWithParent(form, false);
        root.setCenter(split);
        root.setTop(statusBar());
    }

    /** The view's root node. */
    public Node node() {
        return root;
    }

    /**
     * Commits the text of the field being typed in, as Enter would. Menu items and shortcuts do not take the focus,
     * so the window calls this before it saves or starts a run, lest a typed value be left out.
     */
    public void commitPendingEdit() {
        if (root.getScene() != null && root.getScene().getFocusOwner() instanceof javafx.scene.control.TextField f
                && isInside(f) && f.getOnAction() != null) {
            f.getOnAction().handle(new javafx.event.ActionEvent(f, f));
        }
    }

    private boolean isInside(Node n) {
        for (Node p = n; p != null; p = p.getParent()) {
            if (p == root) {
                return true;
            }
        }
        return false;
    }

    /** The sphere preview's model (its rotation, and the click that adds a vertex). */
    public SpherePreviewViewModel preview() {
        return preview;
    }

    private Node previewPane() {
        SphereCanvas sphere = new SphereCanvas(preview, () -> constraint.vertices().insertionIndex());
        VBox.setVgrow(sphere, Priority.ALWAYS);
        Label message = new Label();
        message.setId("preview-message");
        message.getStyleClass().add("preview-message");
        message.setWrapText(true);
        message.textProperty().bind(preview.messageProperty());
        message.visibleProperty().bind(preview.messageProperty().isNotEmpty());
        message.managedProperty().bind(message.visibleProperty());
        Label hint = new Label();
        hint.setId("preview-hint");
        hint.getStyleClass().add("preview-hint");
        hint.setWrapText(true);
        hint.textProperty().bind(javafx.beans.binding.Bindings.when(
                model.shapeProperty().isEqualTo(ConstraintConfig.Shape.POLYGON))
                .then("Drag to turn the sphere; click on it to add a vertex after the one selected in the table.")
                .otherwise("Drag to turn the sphere. Solid: the near side; dashed: the far side."));
        Button face = new Button("Face the centre");
        face.setId("preview-face-center");
        face.setOnAction(e -> preview.faceCenter());
        Button start = new Button("Reset the view");
        start.setId("preview-reset-view");
        start.setOnAction(e -> preview.projectionProperty().set(SpherePreviewViewModel.START));
        HBox buttons = new HBox(6, face, start);
        VBox box = new VBox(6, sphere, message, buttons, hint);
        box.setPadding(new Insets(8));
        box.setMinWidth(260);
        return box;
    }

    private Node statusBar() {
        summary.setId("setup-summary");
        summary.setMaxWidth(Double.MAX_VALUE);
        summary.setMinWidth(0);
        HBox.setHgrow(summary, Priority.ALWAYS);
        Label dirty = new Label("unsaved changes");
        dirty.setId("setup-dirty");
        dirty.getStyleClass().add("setup-dirty");
        dirty.setMinWidth(Region.USE_PREF_SIZE);
        dirty.visibleProperty().bind(model.dirtyProperty());
        Label fileError = new Label();
        fileError.setId("setup-file-error");
        fileError.getStyleClass().add("setup-summary-error");
        fileError.textProperty().bind(model.fileErrorProperty());
        fileError.visibleProperty().bind(model.fileErrorProperty().isNotEmpty());
        fileError.managedProperty().bind(fileError.visibleProperty());
        model.errors().addListener((MapChangeListener<String, String>) c -> refreshSummary());
        refreshSummary();
        HBox bar = new HBox(12, summary, fileError, dirty);
        bar.setPadding(new Insets(6, 10, 6, 10));
        return bar;
    }

    /** One line: "valid", or how many keys have a problem and what they are. */
    private void refreshSummary() {
        int n = model.errors().size();
        summary.getStyleClass().removeAll("setup-summary-ok", "setup-summary-error");
        if (n == 0) {
            summary.setText("The configuration is valid.");
            summary.getStyleClass().add("setup-summary-ok");
            summary.setTooltip(null);
            return;
        }
        String all = String.join("; ", new TreeMap<>(model.errors()).values());
        summary.setText((n == 1 ? "1 problem: " : n + " problems: ") + all);
        summary.getStyleClass().add("setup-summary-error");
        summary.setTooltip(new Tooltip(String.join("\n", new TreeMap<>(model.errors()).values())));
    }
}
