package org.evojoint.gui.limb;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.control.CheckBox;
import javafx.scene.control.Label;
import javafx.scene.control.Slider;
import javafx.stage.Stage;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/**
 * The limb view headless (Monocle, no 3D): a message says why there is no scene, and the controls and the live
 * readout still work.
 */
@ExtendWith(ApplicationExtension.class)
class Limb3DViewHeadlessTest {

    private Limb3DView view;

    @Start
    void start(Stage stage) {
        view = new Limb3DView(LimbFixtures.workspace("regular-cone-20", true, true));
        stage.setScene(new Scene((Parent) view.node(), 1000, 700));
        stage.show();
    }

    @Test
    void withoutThreeDTheControlsAndTheReadoutWork(FxRobot robot) {
        assertThat(view.sphere()).isNull();
        assertThat(robot.lookup("#no-3d").queryAs(Label.class).getText()).contains("no 3D");
        robot.clickOn("#show-training");
        assertThat(view.model().showTrainingProperty().get()).isTrue();
        assertThat(robot.lookup("#show-training").queryAs(CheckBox.class).isSelected()).isTrue();
        robot.interact(() -> robot.lookup("#twist").queryAs(Slider.class).setValue(45));
        assertThat(view.model().twistDegProperty().get()).isEqualTo(45);
        robot.interact(() -> view.model().dragTo(new org.evojoint.quaternion.Vec3(1, 0, 0)));
        assertThat(robot.lookup("#verdict").queryAs(Label.class).getText()).startsWith("exact: invalid");
        assertThat(robot.lookup("#difference").queryAs(Label.class).getText()).startsWith("network vs exact:");
        assertThat(robot.lookup("#limb-source").queryAs(Label.class).getText())
                .isEqualTo("regular-cone-20.net.json on regular-cone-20.json");
    }
}
