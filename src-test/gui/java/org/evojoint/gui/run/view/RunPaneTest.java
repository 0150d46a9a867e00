package org.evojoint.gui.run.view;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicInteger;

import javafx.application.Platform;
import javafx.scene.Scene;
import javafx.scene.chart.LineChart;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.TableRow;
import javafx.scene.control.TableView;
import javafx.stage.Stage;

import org.evojoint.gui.run.GenerationPoint;
import org.evojoint.gui.run.MemberRow;
import org.evojoint.gui.run.RunState;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.run.TinyConfigs;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The run view headless: runs started, paused, resumed and stopped from its buttons; the charts and table fill. */
@ExtendWith(ApplicationExtension.class)
class RunPaneTest {

    @TempDir
    static Path tmp;
    private static final AtomicInteger RUNS = new AtomicInteger();

    private Workspace workspace;
    private RunViewModel vm;
    private RunPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(Platform::runLater, Background.daemonPool());
        vm = workspace.run();
        pane = new RunPane(workspace);
        stage.setScene(new Scene((javafx.scene.Parent) pane.node(), 1200, 800));
        stage.show();
    }

    private void load(FxRobot robot, String json) throws Exception {
        Path file = tmp.resolve("config-" + RUNS.incrementAndGet() + ".json");
        Files.writeString(file, json);
        Path dir = tmp.resolve("run-" + RUNS.get());
        robot.interact(() -> {
            assertThat(workspace.setup().load(file)).isTrue();
            workspace.runDirectoryProperty().set(dir);
        });
    }

    private void waitFor(RunState s) throws Exception {
        try {
            WaitForAsyncUtils.waitFor(90, TimeUnit.SECONDS, () -> vm.getState() == s);
        } catch (TimeoutException e) {
            throw new AssertionError("the run is " + vm.getState() + ", not " + s + " (" + vm.errorProperty().get()
                    + ")", e);
        }
        WaitForAsyncUtils.waitForFxEvents();
    }

    private static int points(LineChart<Number, Number> chart, int series) {
        return chart.getData().get(series).getData().size();
    }

    @SuppressWarnings("unchecked")
    private static TableView<MemberRow> table(FxRobot robot) {
        return robot.lookup("#population").queryAs(TableView.class);
    }

    @Test
    void aTwoGenerationRunFillsTheChartsAndTheTableAndShowsTheFittest(FxRobot robot) throws Exception {
        load(robot, TinyConfigs.json(2));
        Path dir = workspace.runDirectoryProperty().get();

        robot.clickOn("#start");
        waitFor(RunState.COMPLETED);

        RunCharts charts = pane.charts();
        assertThat(points(charts.fitnessChart(), 0)).isEqualTo(2); // best
        assertThat(points(charts.fitnessChart(), 1)).isEqualTo(2); // mean
        assertThat(points(charts.errorChart(), 0)).isEqualTo(2);
        assertThat(points(charts.hiddenChart(), 1)).isEqualTo(2);
        assertThat(points(charts.linksChart(), 0)).isEqualTo(2);
        assertThat(points(charts.curveChart(), 0)).isPositive();
        assertThat(charts.fitnessChart().getData().get(0).getData().get(1).getYValue().doubleValue())
                .isEqualTo(vm.getSeries().get(1).bestFitness());
        assertThat(charts.errorChart().getData().get(0).getData().get(1).getYValue().doubleValue())
                .isEqualTo(Math.log10(vm.getSeries().get(1).bestValidationMse()));
        javafx.scene.chart.NumberAxis errorAxis = (javafx.scene.chart.NumberAxis) charts.errorChart().getYAxis();
        for (GenerationPoint p : vm.getSeries()) { // whole decades around every point
            assertThat(errorAxis.getLowerBound()).isLessThanOrEqualTo(Math.log10(p.bestValidationMse()));
            assertThat(errorAxis.getUpperBound()).isGreaterThanOrEqualTo(Math.log10(p.bestValidationMse()));
        }
        assertThat(errorAxis.getLowerBound()).isEqualTo(Math.floor(errorAxis.getLowerBound()));
        assertThat(errorAxis.getUpperBound()).isEqualTo(Math.floor(errorAxis.getUpperBound()));
        assertThat(table(robot).getItems()).hasSize(4);
        assertThat(workspace.memberProperty().get()).isNotNull();
        assertThat(workspace.memberProperty().get().rank()).isEqualTo(1);
        assertThat(workspace.memberProperty().get().generation()).isEqualTo(1);
        assertThat(workspace.netProperty().get().label()).isEqualTo("generation 1, rank 1");
        assertThat(Files.exists(dir.resolve(EvolutionRun.BEST_NET))).isTrue();
        assertThat(workspace.runDirectoryProperty().get()).isNotEqualTo(dir); // the next run gets a fresh one
        assertThat(robot.lookup("#run-progress-text").queryLabeled().getText())
                .startsWith("completed: 2 of 2 generations completed");
    }

    /**
     * Forty generations of about a second each: time enough to click while one is being evaluated, even on a loaded
     * machine where a robot click takes seconds (with ten, a run once completed before Stop reached it); the stop
     * ends the run long before the fortieth.
     */
    @Test
    void pauseResumeAndStopFromTheButtons(FxRobot robot) throws Exception {
        load(robot, TinyConfigs.slowJson(40));

        // the buttons looked up before the run starts or while it is paused: a lookup walks the scene graph from the
        // test thread, and while the run goes on the charts' nodes change under it
        Button pause = robot.lookup("#pause").queryAs(Button.class);
        robot.clickOn("#start");
        robot.clickOn(pause);
        waitFor(RunState.PAUSED);
        int paused = vm.getSeries().size();
        assertThat(paused).isBetween(1, 39);
        assertThat(points(pane.charts().fitnessChart(), 0)).isEqualTo(paused);
        assertThat(robot.lookup("#resume").queryAs(Button.class).isDisabled()).isFalse();
        assertThat(robot.lookup("#pause").queryAs(Button.class).isDisabled()).isTrue();
        assertThat(robot.lookup("#start").queryAs(Button.class).isDisabled()).isTrue();

        Button stop = robot.lookup("#stop").queryAs(Button.class);
        robot.clickOn("#resume");
        WaitForAsyncUtils.waitFor(60, TimeUnit.SECONDS, () -> vm.getSeries().size() > paused);
        robot.clickOn(stop);
        waitFor(RunState.STOPPED);

        assertThat(vm.getSeries().size()).isBetween(paused + 1, 39);
        assertThat(points(pane.charts().fitnessChart(), 0)).isEqualTo(vm.getSeries().size());
        assertThat(robot.lookup("#continue").queryAs(Button.class).isDisabled()).isFalse();
        assertThat(robot.lookup("#stop").queryAs(Button.class).isDisabled()).isTrue();
        assertThat(robot.lookup("#start").queryAs(Button.class).isDisabled()).isFalse();
    }

    @Test
    void theTableSortsByAColumnAndARowPickedStaysShown(FxRobot robot) throws Exception {
        load(robot, TinyConfigs.json(2));
        robot.clickOn("#start");
        waitFor(RunState.COMPLETED);
        TableView<MemberRow> table = table(robot);

        robot.clickOn(robot.lookup(".column-header").lookup("#links").queryAs(javafx.scene.Node.class));
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(table.getItems()).extracting(MemberRow::links).isSorted();
        robot.clickOn(robot.lookup(".column-header").lookup("#validation-MSE").queryAs(javafx.scene.Node.class));
        robot.clickOn(robot.lookup(".column-header").lookup("#validation-MSE").queryAs(javafx.scene.Node.class));
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(table.getItems()).extracting(MemberRow::validationMse)
                .isSortedAccordingTo(Comparator.<Double>reverseOrder());

        MemberRow picked = table.getItems().stream().filter(r -> r.rank() == 3).findFirst().orElseThrow();
        robot.clickOn(robot.lookup(".table-row-cell").queryAllAs(TableRow.class).stream()
                .filter(r -> picked.equals(r.getItem())).findFirst().orElseThrow());
        WaitForAsyncUtils.waitForFxEvents();

        assertThat(workspace.memberProperty().get().rank()).isEqualTo(3);
        assertThat(workspace.memberProperty().get().member().index()).isEqualTo(picked.index());
        assertThat(workspace.netProperty().get().label()).isEqualTo("generation 1, rank 3");
        assertThat(robot.lookup("#follow-fittest").queryAs(CheckBox.class).isSelected()).isFalse();
    }

    @Test
    void theThreadSpinnerSetsTheWorkspaceThreads(FxRobot robot) {
        robot.interact(() -> workspace.threadsProperty().set(1));
        robot.clickOn(".spinner .increment-arrow-button");
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(workspace.threadsProperty().get()).isEqualTo(2);
    }

    @Test
    void aCliRunDirectoryOpensInTheCharts(FxRobot robot) throws Exception {
        Path dir = tmp.resolve("cli-" + RUNS.incrementAndGet());
        try (EvolutionRun run = EvolutionRun.create(TinyConfigs.generations(3), dir, false)) {
            run.run(1, EvolutionListener.NONE);
        }

        robot.interact(() -> vm.open(dir));
        waitFor(RunState.COMPLETED);

        assertThat(points(pane.charts().fitnessChart(), 0)).isEqualTo(3);
        assertThat(points(pane.charts().linksChart(), 1)).isEqualTo(3);
        assertThat(table(robot).getItems()).hasSize(4);
        assertThat(workspace.memberProperty().get().generation()).isEqualTo(2);
        List<Double> best = vm.getSeries().stream().map(GenerationPoint::bestFitness).toList();
        assertThat(pane.charts().fitnessChart().getData().get(0).getData()).extracting(d -> d.getYValue().doubleValue())
                .isEqualTo(best);
    }

    @Test
    void aRunTheCliIsWritingIsFollowedToItsEnd(FxRobot robot) throws Exception {
        Path dir = tmp.resolve("live-" + RUNS.incrementAndGet());
        RunControl control = new RunControl();
        control.pause(); // after generation 0, until the view has shown it
        EvolutionRun run = EvolutionRun.create(TinyConfigs.generations(4), dir, false);
        CompletableFuture<Void> cli = CompletableFuture.runAsync(() -> {
            try (run) {
                run.run(1, EvolutionListener.NONE, control);
            } catch (InterruptedException e) {
                throw new IllegalStateException(e);
            }
        });

        robot.interact(() -> vm.open(dir));
        WaitForAsyncUtils.waitFor(60, TimeUnit.SECONDS, () -> vm.getSeries().size() == 1);
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);
        assertThat(points(pane.charts().fitnessChart(), 0)).isEqualTo(1);
        assertThat(robot.lookup("#run-progress-text").queryLabeled().getText())
                .startsWith("following: 1 of 4 generations completed");
        control.resume();
        waitFor(RunState.COMPLETED); // read again every second by the application's ticker
        cli.get(60, TimeUnit.SECONDS);

        assertThat(points(pane.charts().fitnessChart(), 0)).isEqualTo(4);
        assertThat(table(robot).getItems()).hasSize(4);
        assertThat(workspace.memberProperty().get().generation()).isEqualTo(3);
    }
}
