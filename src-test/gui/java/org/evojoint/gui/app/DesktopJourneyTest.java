package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

import javafx.scene.Scene;
import javafx.scene.control.TableRow;
import javafx.scene.control.TableView;
import javafx.stage.Stage;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.workspace.Workspace;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/**
 * A user's session in the whole window, on real threads (headless, Monocle): a sample opened, a two-generation
 * evolution started from the run view, paused and resumed, its charts and table filled, an individual selected and
 * its Miller-matrix grid shown, its net exported and read back by core, and a run directory the CLI's engine wrote
 * opened in the same views.
 */
@ExtendWith(ApplicationExtension.class)
class DesktopJourneyTest {

    @TempDir
    Path dir;

    private final ScriptedDialogs dialogs = new ScriptedDialogs();
    private MainWindow window;
    private Workspace ws;

    @Start
    void start(Stage stage) {
        ws = new Workspace(FxThread.get(), Background.daemonPool());
        window = new MainWindow(AppFixtures.model(ws, dir, dialogs), dialogs, stage, null);
        Views.install(window);
        stage.setScene(new Scene(window.root(), 1280, 800));
        stage.show();
    }

    @Test
    void openRunPauseResumeInspectExportAndOpenACliRun(FxRobot robot) throws Exception {
        assertThat(window.tabs().getTabs()).extracting(t -> t.getId())
                .containsExactly("setup", "run", "genome", "limb", "dataset", "track");

        robot.interact(() -> {
            assertThat(window.model().newFromSample(AppFixtures.sample("regular-cone-20.json"))).isTrue();
            ws.setup().generationsProperty().set(2);
            ws.setup().populationProperty().set(6);
            ws.setup().maxEpochsProperty().set(40);
            ws.setup().trainProperty().set(200);
            ws.runDirectoryProperty().set(dir.resolve("gui-run"));
            ws.threadsProperty().set(2);
            window.tabs().getSelectionModel().select(1);
        });
        waitFor(() -> ws.datasetProperty().get() != null, "the sample's dataset");

        robot.clickOn("#start");
        robot.clickOn("#pause");
        waitFor(() -> ws.run().getState() == RunState.PAUSED, "the run to pause after its first generation");
        assertThat(ws.run().getSeries()).hasSize(1);
        robot.clickOn("#resume");
        waitFor(() -> ws.run().getState() == RunState.COMPLETED, "the run to complete");
        WaitForAsyncUtils.waitForFxEvents();

        assertThat(ws.run().getSeries()).extracting(p -> p.generation()).containsExactly(0, 1);
        TableView<?> table = robot.lookup("#population").queryAs(TableView.class);
        assertThat(table.getItems()).hasSize(6);
        assertThat(Files.isRegularFile(dir.resolve("gui-run").resolve(EvolutionRun.BEST_NET))).isTrue();

        // the third row of the table, by the user's click
        TableRow<?> third = robot.from(table).lookup(".table-row-cell").queryAllAs(TableRow.class).stream()
                .filter(r -> r.getIndex() == 2).findFirst().orElseThrow();
        robot.clickOn(third);
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(ws.memberProperty().get().rank()).isEqualTo(3);
        robot.interact(() -> window.tabs().getSelectionModel().select(2));
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(robot.lookup("#genome-title").queryLabeled().getText()).contains("generation 1, rank 3");

        Path exported = dir.resolve("third.net.json");
        robot.interact(() -> assertThat(window.model().exportNet(exported)).isTrue());
        NetFile read = NetFile.read(exported);
        assertThat(read.network()).isEqualTo(ws.memberProperty().get().member().network().foldGains());
        assertThat(read.constraint()).isEqualTo(ws.setup().config().orElseThrow().constraint());

        // a run directory written by the engine the CLI uses
        Path cli = dir.resolve("cli-run");
        RunConfig tiny = AppFixtures.tiny(3);
        try (EvolutionRun run = EvolutionRun.create(tiny, cli, false)) {
            run.run(1, EvolutionListener.NONE, new RunControl());
        }
        dialogs.answer(UnsavedChoice.DISCARD); // the edited sample is not silently dropped: the window asks
        robot.interact(() -> assertThat(window.model().openRunDirectory(cli)).isTrue());
        assertThat(dialogs.asked).contains("unsaved regular-cone-20");
        waitFor(() -> ws.run().getSeries().size() == 3, "the CLI run's three generations");
        assertThat(ws.run().getState()).isEqualTo(RunState.COMPLETED);
        assertThat(ws.setup().nameProperty().get()).isEqualTo("tiny-app");
        // the fittest of its last generation is selected, and it is the net the 3D view shows and Export writes
        waitFor(() -> ws.memberProperty().get() != null && ws.memberProperty().get().generation() == 2,
                "the CLI run's fittest selected");
        assertThat(ws.netProperty().get().net().network())
                .isEqualTo(ws.memberProperty().get().member().network().foldGains());
    }

    private static void waitFor(BooleanSupplier condition, String what) throws Exception {
        try {
            WaitForAsyncUtils.waitFor(120, TimeUnit.SECONDS, () -> {
                boolean[] ok = new boolean[1];
                WaitForAsyncUtils.asyncFx(() -> ok[0] = condition.getAsBoolean()).get();
                return ok[0];
            });
        } catch (java.util.concurrent.TimeoutException e) {
            throw new AssertionError("timed out waiting for " + what, e);
        }
    }
}
