package org.evojoint.gui.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import javafx.application.ConditionalFeature;
import javafx.application.Platform;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.Slider;
import javafx.stage.Stage;

import org.evojoint.correction.BatchCorrection;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

import org.evojoint.gui.limb.LimbFixtures;

/**
 * The track pane headless (Monocle, no 3D): it says that 3D is missing where the scene would be, and the
 * timeline, the chart and the export work without it.
 */
@ExtendWith(ApplicationExtension.class)
class TrackPaneTest {

    @TempDir
    Path tmp;

    private TrackPane pane;

    @Start
    void start(Stage stage) {
        pane = new TrackPane(LimbFixtures.workspace("irregular-shoulder", true, false));
        stage.setScene(new Scene((Parent) pane.node(), 1000, 700));
        stage.show();
    }

    @Test
    void withoutThreeDTheRestOfThePaneWorks(FxRobot robot) throws Exception {
        assertThat(Platform.isSupported(ConditionalFeature.SCENE3D)).isFalse();
        assertThat(robot.lookup("#no-3d").queryAs(Label.class).getText()).contains("no 3D");
        assertThat(pane.sphere()).isNull();
        assertThat(robot.lookup("#play").queryAs(Button.class).isDisabled()).isTrue();

        robot.interact(() -> pane.model().open(TrackViewModelTest.sampleTrack()));
        Track t = pane.model().trackProperty().get();
        assertThat(pane.series(0).getData()).hasSize(240);
        assertThat(pane.series(1).getData().get(77).getYValue().doubleValue()).isEqualTo(t.networkErrorDeg(77));
        Slider scrub = robot.lookup("#scrub").queryAs(Slider.class);
        assertThat(scrub.getMax()).isEqualTo(239);
        assertThat(robot.lookup("#play").queryAs(Button.class).isDisabled()).isFalse();

        robot.interact(() -> scrub.setValue(120));
        assertThat(pane.model().frameProperty().get()).isEqualTo(120);
        assertThat(pane.series(2).getData().get(0).getXValue().intValue()).isEqualTo(120);
        assertThat(robot.lookup("#frame-info").queryAs(Label.class).getText()).startsWith("frame 120 of 239");

        robot.clickOn("#play");
        assertThat(pane.model().playingProperty().get()).isTrue();
        assertThat(robot.lookup("#play").queryAs(Button.class).getText()).isEqualTo("Pause");
        // the pane's timer plays it on, 30 frames per second of wall time
        WaitForAsyncUtils.waitFor(10, TimeUnit.SECONDS, () -> pane.model().frameProperty().get() > 123);
        robot.clickOn("#play");
        assertThat(pane.model().playingProperty().get()).isFalse();
        assertThat(scrub.getValue()).isEqualTo(pane.model().frameProperty().get());

        Path out = tmp.resolve("out.csv"), direct = tmp.resolve("direct.csv");
        robot.interact(() -> pane.model().export(out));
        Path net = LimbFixtures.samples().resolve("nets/irregular-shoulder.net.json");
        BatchCorrection.run(NetFile.read(net), net.toString(), TrackViewModelTest.sampleTrack(), direct, false);
        assertThat(Files.readAllBytes(out)).isEqualTo(Files.readAllBytes(direct));
        assertThat(robot.lookup("#track-status").queryAs(Label.class).getText()).startsWith("wrote ");
    }
}
