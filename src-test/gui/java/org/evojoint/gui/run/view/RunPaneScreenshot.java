package org.evojoint.gui.run.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;

import javax.imageio.ImageIO;

import javafx.application.Platform;
import javafx.scene.Scene;
import javafx.scene.image.PixelReader;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.evojoint.gui.run.RunDirectories;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/**
 * Not a check but a picture: runs samples/regular-cone-20.json cut to 5 generations in the run view and saves the
 * view as DIR/run-view.png while generation 3 is being evaluated (a minute or two of CPU). Its name is outside
 * surefire's default includes, so the suite never runs it; run it with
 * {@code mvn -B -q -ntp -pl gui -am verify -Dtest=RunPaneScreenshot -Dsurefire.failIfNoSpecifiedTests=false
 * -Devojoint.screenshots=$PWD/docs/images}. Without the property it is skipped.
 */
@ExtendWith(ApplicationExtension.class)
class RunPaneScreenshot {

    private static final String PROPERTY = "evojoint.screenshots";

    private Workspace workspace;
    private Stage stage;

    @BeforeAll
    static void onlyWhenAsked() {
        Assumptions.assumeTrue(System.getProperty(PROPERTY) != null, "no -D" + PROPERTY + "=DIR");
    }

    @Start
    void start(Stage stage) {
        this.stage = stage;
        workspace = new Workspace(Platform::runLater, Background.daemonPool());
        RunPane pane = new RunPane(workspace);
        stage.setScene(new Scene((javafx.scene.Parent) pane.node(), 1280, 800));
        stage.show();
    }

    @Test
    void runViewWithARealRun(FxRobot robot) throws Exception {
        Path sample = Path.of(System.getProperty("evojoint.samples", "../samples"), "regular-cone-20.json");
        robot.interact(() -> {
            assertThat(workspace.setup().load(sample)).isTrue();
            workspace.setup().generationsProperty().set(5);
            workspace.runDirectoryProperty().set(RunDirectories.suggest(Path.of("target", "screenshot-runs"),
                    "regular-cone-20"));
            assertThat(workspace.startRun()).isTrue();
        });
        RunViewModel vm = workspace.run();
        WaitForAsyncUtils.waitFor(30, TimeUnit.MINUTES, () -> vm.getSeries().size() == 3
                && vm.individualsDoneProperty().get() >= vm.individualsTotalProperty().get() / 2);
        WaitForAsyncUtils.waitForFxEvents();
        Path out = Files.createDirectories(Path.of(System.getProperty(PROPERTY))).resolve("run-view.png");
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = stage.getScene().getRoot().snapshot(null, null));
        ImageIO.write(toAwt(shot[0]), "png", out.toFile());
        robot.interact(vm::stop);
        WaitForAsyncUtils.waitFor(5, TimeUnit.MINUTES, () -> !vm.getState().isActive());
    }

    private static BufferedImage toAwt(WritableImage image) {
        int w = (int) image.getWidth();
        int h = (int) image.getHeight();
        BufferedImage b = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        PixelReader r = image.getPixelReader();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                b.setRGB(x, y, r.getArgb(x, y));
            }
        }
        return b;
    }
}
