package org.evojoint.gui.fx;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.scene.Group;
import javafx.scene.PerspectiveCamera;
import javafx.scene.Scene;
import javafx.scene.SceneAntialiasing;
import javafx.scene.SnapshotParameters;
import javafx.scene.SubScene;
import javafx.scene.image.WritableImage;
import javafx.scene.paint.Color;
import javafx.scene.paint.PhongMaterial;
import javafx.scene.shape.Sphere;
import javafx.stage.Stage;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** The 3D test setup itself: a red sphere in a sub-scene renders red pixels at its centre and none at a corner. */
@Tag("scene3d")
@ExtendWith(ApplicationExtension.class)
class Scene3dSmokeTest {

    private SubScene sub;

    @BeforeAll
    static void display() {
        Displays.assumeDisplay();
    }

    @Start
    void start(Stage stage) {
        Displays.requireScene3d();
        Sphere s = new Sphere(1);
        s.setMaterial(new PhongMaterial(Color.RED));
        PerspectiveCamera cam = new PerspectiveCamera(true);
        cam.setTranslateZ(-5);
        sub = new SubScene(new Group(s), 200, 200, true, SceneAntialiasing.DISABLED);
        sub.setCamera(cam);
        sub.setFill(Color.WHITE);
        stage.setScene(new Scene(new Group(sub), 200, 200));
        stage.show();
    }

    @Test
    void aSphereRenders(FxRobot robot) {
        WritableImage[] img = new WritableImage[1];
        robot.interact(() -> img[0] = sub.snapshot(new SnapshotParameters(), null));
        Color centre = img[0].getPixelReader().getColor(100, 100);
        Color corner = img[0].getPixelReader().getColor(3, 3);
        assertThat(centre.getRed()).isGreaterThan(0.5);
        assertThat(centre.getGreen()).isLessThan(0.3);
        assertThat(corner).isEqualTo(Color.WHITE);
    }
}
