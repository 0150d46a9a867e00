package org.evojoint.gui.limb;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.SnapshotParameters;
import javafx.scene.control.Label;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

import org.evojoint.gui.fx.Displays;

/**
 * The whole limb view on the irregular sample, with arcs of the worst patterns, the training and validation
 * markers and the limb posed outside the constraint: the arcs' and the posed limbs' colours are drawn and the
 * readout names the verdict. Saves the picture to target/screenshots for a person to look at.
 */
@Tag("scene3d")
@ExtendWith(ApplicationExtension.class)
class LimbViewScreenshotTest {

    private Limb3DView view;

    @BeforeAll
    static void display() {
        Displays.assumeDisplay();
    }

    @Start
    void start(Stage stage) {
        Displays.requireScene3d();
        view = new Limb3DView(LimbFixtures.workspace("irregular-shoulder", true, true));
        stage.setScene(new Scene((Parent) view.node(), 1100, 700));
        stage.show();
    }

    private static int count(WritableImage img, int rgb, double tolerance) {
        double r = ((rgb >> 16) & 255) / 255.0, g = ((rgb >> 8) & 255) / 255.0, b = (rgb & 255) / 255.0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                var c = img.getPixelReader().getColor(x, y);
                n += Math.abs(c.getRed() - r) + Math.abs(c.getGreen() - g) + Math.abs(c.getBlue() - b) <= tolerance
                        ? 1 : 0;
            }
        }
        return n;
    }

    @Test
    void arcsMarkersAndThePosedLimbAreDrawn(FxRobot robot) {
        LimbViewModel m = view.model();
        WritableImage[] img = new WritableImage[2];
        robot.interact(() -> {
            m.arcsProperty().set(ArcSelection.NONE);
            img[0] = view.sphere().subScene().snapshot(new SnapshotParameters(), null);
            m.arcsProperty().set(ArcSelection.WORST);
            m.worstCountProperty().set(40);
            m.showTrainingProperty().set(true);
            m.showValidationProperty().set(true);
            m.twistDegProperty().set(30);
            m.dragTo(new Vec3(-0.8, 0.3, 0.5));
        });
        robot.interact(() -> img[1] = view.node().snapshot(new SnapshotParameters(), null));
        LimbFixtures.png(img[1], Path.of("target/screenshots/limb-view-irregular.png"));
        WritableImage[] sub = new WritableImage[1];
        robot.interact(() -> sub[0] = view.sphere().subScene().snapshot(new SnapshotParameters(), null));
        assertThat(count(sub[0], SceneColors.NETWORK, 0.12)).isGreaterThan(count(img[0], SceneColors.NETWORK, 0.12) + 50);
        assertThat(count(sub[0], SceneColors.TRAINING, 0.12)).isGreaterThan(100);
        assertThat(robot.lookup("#verdict").queryAs(Label.class).getText()).startsWith("exact: invalid");
    }
}
