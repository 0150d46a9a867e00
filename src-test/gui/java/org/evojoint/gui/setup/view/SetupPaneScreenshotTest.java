package org.evojoint.gui.setup.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import javafx.scene.Node;
import javafx.scene.Scene;
import javafx.scene.control.ScrollPane;
import javafx.scene.image.Image;
import javafx.stage.Stage;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.setup.Snapshots;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/**
 * The setup view at 1280x800 with each sample and with errors, saved as PNG files under target/screenshots/setup
 * for a person to look at (the window, and once the whole form, which the window shows in a scroll pane).
 */
@ExtendWith(ApplicationExtension.class)
class SetupPaneScreenshotTest {

    private Workspace workspace;
    private SetupPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        pane = new SetupPane(workspace);
        stage.setScene(new Scene((javafx.scene.Parent) pane.node(), 1280, 800));
        stage.show();
    }

    @Test
    void eachSampleIsDrawnAndSaved(FxRobot robot) throws Exception {
        Path out = Path.of("target", "screenshots", "setup");
        for (String sample : List.of("regular-cone-20.json", "irregular-shoulder.json",
                "irregular-shoulder-3-layers.json")) {
            robot.interact(() -> assertThat(workspace.setup().load(SetupPaneTest.samples().resolve(sample))).isTrue());
            robot.sleep(100);
            String name = sample.replace(".json", "");
            boolean wholeForm = sample.equals("irregular-shoulder.json"); // the form is the same for the others
            Image[] shots = new Image[2];
            robot.interact(() -> {
                Node root = pane.node();
                shots[0] = root.snapshot(null, null);
                if (wholeForm) {
                    shots[1] = ((ScrollPane) root.lookup("#setup-form")).getContent().snapshot(null, null);
                }
            });
            Snapshots.writePng(shots[0], out.resolve(name + ".png"));
            if (wholeForm) {
                Snapshots.writePng(shots[1], out.resolve(name + "-form.png"));
            }
            assertThat(shots[0].getWidth()).isEqualTo(1280);
            assertThat(Files.size(out.resolve(name + ".png"))).isGreaterThan(10_000);
        }
        // and with errors: a crossing polygon, a typed text that is no number, a value out of range
        robot.interact(() -> {
            SetupViewModel m = workspace.setup();
            m.load(SetupPaneTest.samples().resolve("irregular-shoulder.json"));
            m.moveVertexDown(0);
            m.commitInt("dataset.train", "abc", m.trainProperty());
            m.populationProperty().set(1);
            pane.preview().faceCenter();
        });
        robot.sleep(100);
        Image[] shot = new Image[1];
        robot.interact(() -> shot[0] = pane.node().snapshot(null, null));
        Snapshots.writePng(shot[0], out.resolve("errors.png"));
    }
}
