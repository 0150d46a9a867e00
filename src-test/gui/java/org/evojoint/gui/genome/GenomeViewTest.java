package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.control.Label;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.fx.PngSnapshots;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** Selecting an individual shows its genome and its network side by side. */
@ExtendWith(ApplicationExtension.class)
class GenomeViewTest {

    private Workspace workspace;
    private GenomeView view;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        view = new GenomeView(workspace);
        stage.setScene(new Scene((Parent) view.node(), 1400, 700));
        stage.show();
    }

    @Test
    void bothHalvesFollowTheSelection(FxRobot robot) {
        assertThat(robot.lookup("#genome-title").queryAs(Label.class).getText()).isEqualTo(GenomeGridViewModel.NO_MEMBER);

        robot.interact(() -> workspace.memberProperty().set(Evolved.best()));
        WaitForAsyncUtils.waitForFxEvents();

        GenomeGrid grid = view.grid().model().gridProperty().get();
        NetworkGraph graph = view.graph().model().graphProperty().get();
        assertThat(graph.links()).hasSize(grid.phenotype().links());
        assertThat(robot.lookup("#graph-title").queryAs(Label.class).getText()).startsWith("Network of generation 0");
        assertThat(view.grid().canvas().cellSize()).isGreaterThan(10);
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = view.node().snapshot(null, null));
        PngSnapshots.save(shot[0], "genome-view");
    }
}
