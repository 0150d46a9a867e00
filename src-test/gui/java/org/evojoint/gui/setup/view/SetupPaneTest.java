package org.evojoint.gui.setup.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javafx.geometry.Bounds;
import javafx.geometry.Point2D;
import javafx.scene.Node;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.TableView;
import javafx.scene.control.TextField;
import javafx.scene.input.KeyCode;
import javafx.stage.Stage;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** The setup view headless (Monocle): a sample's vertices in the table, editing them, typed errors, the preview. */
@ExtendWith(ApplicationExtension.class)
class SetupPaneTest {

    private Workspace workspace;
    private SetupViewModel model;
    private SetupPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        model = workspace.setup();
        pane = new SetupPane(workspace);
        stage.setScene(new Scene((Parent) pane.node(), 1280, 800));
        stage.show();
    }

    @Test
    void theShoulderSamplesVerticesAreInTheTableAndTheirEditsReachThePreview(FxRobot robot) throws Exception {
        Path sample = samples().resolve("irregular-shoulder.json");
        robot.interact(() -> assertThat(model.load(sample)).isTrue());
        TableView<?> table = robot.lookup("#vertex-table").queryAs(TableView.class);
        List<Vec3> expected = ((ConstraintConfig.Polygon) ConfigReader.read(sample).constraint()).vertices();
        assertThat(table.getItems()).hasSize(16);
        assertThat(((VertexTable.Row) table.getItems().get(5)).vertex()).isEqualTo(expected.get(5));
        assertThat(pane.preview().boundaryProperty().get()).hasSize(16);
        assertThat(model.dirtyProperty().get()).isFalse();
        assertThat(robot.lookup("#setup-dirty").queryAs(Label.class).isVisible()).isFalse();

        // add after vertex 3: between 3 and 4, the polygon stays simple
        robot.interact(() -> table.getSelectionModel().select(3));
        robot.clickOn("#vertex-add");
        assertThat(table.getItems()).hasSize(17);
        assertThat(pane.preview().boundaryProperty().get()).hasSize(17);
        assertThat(model.dirtyProperty().get()).isTrue();
        assertThat(robot.lookup("#setup-dirty").queryAs(Label.class).isVisible()).isTrue();
        assertThat(model.validProperty().get()).isTrue();
        assertThat(table.getSelectionModel().getSelectedIndex()).isEqualTo(4);
        robot.clickOn("#vertex-remove");
        assertThat(model.vertices()).containsExactlyElementsOf(expected);

        // moving vertex 0 down makes the boundary cross itself: core's message under the table and the preview
        robot.interact(() -> table.getSelectionModel().select(0));
        robot.clickOn("#vertex-down");
        assertThat(model.vertices().get(1)).isEqualTo(expected.get(0));
        String message = model.errors().get("constraint.vertices");
        assertThat(message).startsWith("constraint.vertices: ").contains("not simple");
        assertThat(robot.lookup("#preview-message").queryAs(Label.class).getText()).isEqualTo(message);
        assertThat(robot.lookup("#constraint-polygon-vertices-error").queryAs(Label.class).getText())
                .isEqualTo(message);
        assertThat(table.getPseudoClassStates()).contains(FormRows.INVALID);
        assertThat(model.validProperty().get()).isFalse();
        robot.clickOn("#vertex-up");
        assertThat(model.vertices()).containsExactlyElementsOf(expected);
        assertThat(model.validProperty().get()).isTrue();
        assertThat(robot.lookup("#preview-message").queryAs(Label.class).isVisible()).isFalse();
    }

    @Test
    void aVertexCellIsEditedInTheTable(FxRobot robot) throws Exception {
        robot.interact(() -> assertThat(model.load(samples().resolve("irregular-shoulder.json"))).isTrue());
        @SuppressWarnings("unchecked")
        TableView<VertexTable.Row> table = robot.lookup("#vertex-table").queryAs(TableView.class);
        Vec3 before = model.vertices().get(0);
        javafx.scene.control.TableColumn<VertexTable.Row, ?> y = table.getColumns().get(2);
        robot.interact(() -> table.edit(0, y));
        robot.write("-0.2").type(KeyCode.ENTER);
        assertThat(model.vertices().get(0)).isEqualTo(new Vec3(before.x(), -0.2, before.z()));
        assertThat(model.dirtyProperty().get()).isTrue();

        robot.interact(() -> table.edit(0, y));
        robot.write("south").type(KeyCode.ENTER);
        assertThat(model.vertices().get(0).y()).isEqualTo(-0.2);
        assertThat(robot.lookup("#constraint-polygon-vertices-error").queryAs(Label.class).getText())
                .isEqualTo("constraint.vertices[0]: components must be finite numbers, got the string \"south\"");
        assertThat(model.validProperty().get()).isFalse();
    }

    @Test
    void theBoundaryIsDrawnWhereTheProjectionPutsIt(FxRobot robot) {
        // the default cone, 45 degrees about +Y: a near point of its circle is drawn in the boundary's colour
        SphereCanvas sphere = robot.lookup("#sphere-preview").queryAs(SphereCanvas.class);
        Vec3 near = pane.preview().boundaryProperty().get().get(0).stream()
                .max(java.util.Comparator.comparingDouble(
                        v -> pane.preview().projectionProperty().get().project(v).depth()))
                .orElseThrow();
        double[] px = sphere.toPixel(near);
        javafx.scene.image.Image[] shot = new javafx.scene.image.Image[1];
        robot.interact(() -> shot[0] = sphere.snapshot(null, null));
        javafx.scene.paint.Color c = shot[0].getPixelReader().getColor((int) Math.round(px[0]),
                (int) Math.round(px[1]));
        assertThat(c.getRed()).as(c.toString()).isGreaterThan(0.7);
        assertThat(c.getBlue()).as(c.toString()).isLessThan(0.4);
        javafx.scene.paint.Color middle = shot[0].getPixelReader().getColor((int) (sphere.getWidth() * 0.5 + 30),
                (int) (sphere.getHeight() * 0.5 + 60));
        assertThat(middle.getRed()).as("the sphere's shading, not the boundary").isGreaterThan(0.7);
        assertThat(middle.getBlue()).isGreaterThan(0.7);
    }

    @Test
    void aNonNumberTypedInAFieldShowsTheCliMessageBesideIt(FxRobot robot) {
        TextField train = robot.lookup("#dataset-train").queryAs(TextField.class);
        robot.interact(train::requestFocus);
        robot.interact(train::selectAll);
        robot.write("abc").type(KeyCode.ENTER);
        String cli = "dataset.train: must be an integer, got the string \"abc\"";
        assertThat(model.errors()).containsEntry("dataset.train", cli);
        Label error = robot.lookup("#dataset-train-error").queryAs(Label.class);
        assertThat(error.getText()).isEqualTo(cli);
        assertThat(error.isVisible()).isTrue();
        assertThat(train.getPseudoClassStates()).contains(FormRows.INVALID);
        assertThat(train.getText()).isEqualTo("abc");
        assertThat(robot.lookup("#setup-summary").queryAs(Label.class).getText()).isEqualTo("1 problem: " + cli);
        assertThat(model.validProperty().get()).isFalse();

        robot.interact(train::selectAll);
        robot.write("250").type(KeyCode.ENTER);
        assertThat(model.trainProperty().get()).isEqualTo(250);
        assertThat(error.isVisible()).isFalse();
        assertThat(train.getPseudoClassStates()).doesNotContain(FormRows.INVALID);
        assertThat(model.validProperty().get()).isTrue();
        assertThat(robot.lookup("#setup-summary").queryAs(Label.class).getText())
                .isEqualTo("The configuration is valid.");
    }

    @Test
    void openingAFileShowsItsValuesInPlaceOfRefusedTexts(FxRobot robot) throws Exception {
        TextField train = robot.lookup("#dataset-train").queryAs(TextField.class);
        TextField axisX = robot.lookup("#limb-axis-x").queryAs(TextField.class);
        robot.interact(() -> {
            train.setText("abc");
            train.fireEvent(new javafx.event.ActionEvent());
            axisX.setText("?");
            axisX.fireEvent(new javafx.event.ActionEvent());
        });
        assertThat(model.errors()).containsOnlyKeys("dataset.train", "limb.axis");
        // the sample has the same train size and limb axis as the default: no property changes, the texts do
        robot.interact(() -> assertThat(model.load(samples().resolve("regular-cone-20.json"))).isTrue());
        assertThat(train.getText()).isEqualTo("1000");
        assertThat(axisX.getText()).isEqualTo("0");
        assertThat(model.errors()).isEmpty();
        assertThat(train.getPseudoClassStates()).doesNotContain(FormRows.INVALID);
    }

    @Test
    void aTextBeingTypedIsCommittedBeforeTheWindowSavesOrStarts(FxRobot robot) {
        TextField generations = robot.lookup("#evolution-generations").queryAs(TextField.class);
        robot.interact(generations::requestFocus);
        robot.interact(generations::selectAll);
        robot.write("7");
        assertThat(model.generationsProperty().get()).isEqualTo(50); // no Enter yet, the focus still there
        robot.interact(pane::commitPendingEdit);
        assertThat(model.generationsProperty().get()).isEqualTo(7);
        assertThat(model.config().orElseThrow().evolution().generations()).isEqualTo(7);
    }

    @Test
    void aValueOutOfRangeGetsCoresMessageAndTheResetButtonRestoresTableOne(FxRobot robot) {
        TextField population = robot.lookup("#evolution-population").queryAs(TextField.class);
        robot.interact(population::requestFocus);
        robot.interact(population::selectAll);
        robot.write("1").type(KeyCode.ENTER);
        assertThat(robot.lookup("#evolution-population-error").queryAs(Label.class).getText())
                .isEqualTo("evolution.population: must be an integer in [2, 100000], got 1");
        assertThat(model.validProperty().get()).isFalse();
        Button reset = robot.lookup("#reset-evolution").queryAs(Button.class);
        robot.interact(reset::fire);
        assertThat(population.getText()).isEqualTo("20");
        assertThat(model.validProperty().get()).isTrue();
    }

    @Test
    void aClickOnTheSphereAddsAVertexThere(FxRobot robot) throws Exception {
        robot.interact(() -> assertThat(model.load(samples().resolve("irregular-shoulder.json"))).isTrue());
        SphereCanvas sphere = robot.lookup("#sphere-preview").queryAs(SphereCanvas.class);
        Bounds b = sphere.localToScreen(sphere.getBoundsInLocal());
        TableView<?> table = robot.lookup("#vertex-table").queryAs(TableView.class);
        robot.interact(() -> table.getSelectionModel().select(15));
        // the pixel a third of the radius right of the middle: the direction the preview shows there
        double px = sphere.getWidth() / 2 + sphere.radius() / 3, py = sphere.getHeight() / 2;
        Vec3 there = pane.preview().pointAt(sphere.toUnitX(px), sphere.toUnitY(py)).orElseThrow();
        robot.clickOn(new Point2D(b.getMinX() + px, b.getMinY() + py));
        assertThat(model.vertices()).hasSize(17);
        assertThat(model.vertices().get(16).distanceTo(there)).isLessThan(0.02); // within a pixel or so
        assertThat(model.dirtyProperty().get()).isTrue();

        // a drag turns the sphere and adds nothing
        var before = pane.preview().projectionProperty().get();
        robot.drag(new Point2D(b.getMinX() + px, b.getMinY() + py)).moveBy(60, 20).release(
                javafx.scene.input.MouseButton.PRIMARY);
        assertThat(model.vertices()).hasSize(17);
        assertThat(pane.preview().projectionProperty().get()).isNotEqualTo(before);
    }

    @Test
    void everyDocumentedKeyHasAFieldWithItsTooltip(FxRobot robot) {
        for (String key : KeyHelp.keys()) {
            Node n = robot.lookup("#" + FormRows.id(key)).query();
            assertThat(n).as(key).isNotNull();
            assertThat(robot.lookup("#" + FormRows.id(key) + "-error").tryQuery()).as(key).isPresent();
        }
        TextField train = robot.lookup("#dataset-train").queryAs(TextField.class);
        assertThat(train.getTooltip().getText()).startsWith("dataset.train: training patterns")
                .contains("default 1000");
        assertThat(robot.lookup("#evolution-generations-default").queryAs(Label.class).getText())
                .isEqualTo("default 50");
    }

    @Test
    void theTargetHemisphereIsAChoiceLikeTheTargetAndReachesTheConfiguration(FxRobot robot) {
        @SuppressWarnings("unchecked")
        ComboBox<TargetHemisphere> sheet = robot.lookup("#dataset-targetHemisphere").queryAs(ComboBox.class);
        assertThat(sheet.getItems()).containsExactly(TargetHemisphere.INPUT, TargetHemisphere.CANONICAL);
        assertThat(sheet.getValue()).isEqualTo(TargetHemisphere.INPUT);
        assertThat(sheet.getTooltip().getText()).startsWith("dataset.targetHemisphere: which of the two quaternions")
                .contains("default \"input\"");
        assertThat(robot.lookup("#dataset-targetHemisphere-default").queryAs(Label.class).getText())
                .isEqualTo("default \"input\"");
        // a correction has a second quaternion; the default target, an endpoint, has none
        robot.interact(() -> model.targetProperty().set(TargetKind.CORRECTION));
        robot.clickOn(sheet);
        robot.clickOn("canonical");
        assertThat(model.dataset().targetHemisphereProperty().get()).isEqualTo(TargetHemisphere.CANONICAL);
        assertThat(model.config().orElseThrow().dataset().targetHemisphere()).isEqualTo(TargetHemisphere.CANONICAL);
        robot.interact(() -> model.resetDataset());
        assertThat(sheet.getValue()).isEqualTo(TargetHemisphere.INPUT);
    }

    @Test
    void theBoundaryShareIsTypedInTheFormAndItsBandIsEditableOnlyWithIt(FxRobot robot) {
        TextField share = robot.lookup("#dataset-boundaryShare").queryAs(TextField.class);
        TextField band = robot.lookup("#dataset-boundaryBandDeg").queryAs(TextField.class);
        assertThat(share.getText()).isEmpty();
        assertThat(band.getText()).isEqualTo("10");
        assertThat(band.isDisabled()).isTrue();
        assertThat(share.getTooltip().getText()).startsWith("dataset.boundaryShare: when set, the exact share of the"
                + " training split's patterns").contains("default null");
        assertThat(robot.lookup("#dataset-boundaryBandDeg-default").queryAs(Label.class).getText())
                .isEqualTo("default 10");

        robot.interact(share::requestFocus);
        robot.write("0.4").type(KeyCode.ENTER);
        assertThat(band.isDisabled()).isFalse();
        robot.interact(band::requestFocus);
        robot.interact(band::selectAll);
        robot.write("6").type(KeyCode.ENTER);
        assertThat(model.config().orElseThrow().dataset().boundaryFocus())
                .contains(new org.evojoint.dataset.BoundaryFocus(0.4, 6));
        assertThat(model.dirtyProperty().get()).isTrue();

        robot.interact(band::selectAll);
        robot.write("0").type(KeyCode.ENTER);
        assertThat(robot.lookup("#dataset-boundaryBandDeg-error").queryAs(Label.class).getText())
                .isEqualTo("dataset.boundaryBandDeg: must be in (0, 90], got 0");
        robot.interact(() -> model.resetDataset());
        assertThat(share.getText()).isEmpty();
        assertThat(band.getText()).isEqualTo("10");
        assertThat(band.isDisabled()).isTrue();
        assertThat(model.validProperty().get()).isTrue();
    }

    /** The repository's samples/, found upwards from the working directory. */
    static Path samples() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isDirectory(p.resolve("samples")) && Files.exists(p.resolve("pom.xml"))) {
                return p.resolve("samples");
            }
        }
        throw new IllegalStateException("no samples/ above " + Path.of("").toAbsolutePath());
    }
}
