package org.evojoint.gui.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.SnapshotParameters;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

import org.evojoint.gui.fx.Displays;
import org.evojoint.gui.limb.LimbFixtures;
import org.evojoint.gui.limb.SceneColors;

/**
 * The track pane in 3D on the sample track: at a frame outside the constraint, the three limbs and their trails
 * are drawn (their colours appear). Saves the picture to target/screenshots.
 */
@Tag("scene3d")
@ExtendWith(ApplicationExtension.class)
class TrackPaneScreenshotTest {

    private TrackPane pane;

    @BeforeAll
    static void display() {
        Displays.assumeDisplay();
    }

    @Start
    void start(Stage stage) {
        Displays.requireScene3d();
        pane = new TrackPane(LimbFixtures.workspace("irregular-shoulder", true, false));
        stage.setScene(new Scene((Parent) pane.node(), 1100, 760));
        stage.show();
    }

    private static int count(WritableImage img, int rgb) {
        double r = ((rgb >> 16) & 255) / 255.0, g = ((rgb >> 8) & 255) / 255.0, b = (rgb & 255) / 255.0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                var c = img.getPixelReader().getColor(x, y);
                n += Math.abs(c.getRed() - r) + Math.abs(c.getGreen() - g) + Math.abs(c.getBlue() - b) < 0.15 ? 1 : 0;
            }
        }
        return n;
    }

    @Test
    void theLimbsAndTheirTrailsAreDrawn(FxRobot robot) {
        robot.interact(() -> pane.model().open(TrackViewModelTest.sampleTrack()));
        Track t = pane.model().trackProperty().get();
        // a frame corrected by more than 15 degrees where the net's limb is farthest from the exact one, so that
        // neither hides the other (a good net's limb can cover the exact one's almost entirely)
        int f = 0;
        for (int i = 60; i < t.size(); i++) {
            if (!t.frame(i).exact().valid() && t.correctionDeg(i) > 15
                    && (f == 0 || t.networkErrorDeg(i) > t.networkErrorDeg(f))) {
                f = i;
            }
        }
        int frame = f;
        robot.interact(() -> pane.model().frameProperty().set(frame));
        WritableImage[] img = new WritableImage[2];
        robot.interact(() -> img[0] = pane.node().snapshot(new SnapshotParameters(), null));
        LimbFixtures.png(img[0], Path.of("target/screenshots/track-pane.png"));
        robot.interact(() -> img[1] = pane.sphere().subScene().snapshot(new SnapshotParameters(), null));
        assertThat(count(img[1], SceneColors.EXACT)).isGreaterThan(30);
        assertThat(count(img[1], SceneColors.NETWORK)).isGreaterThan(30);
        assertThat(count(img[1], SceneColors.BOUNDARY)).isGreaterThan(30);
    }
}
