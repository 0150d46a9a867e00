package org.evojoint.gui.run.view;

import org.evojoint.gui.run.EpochPoint;
import org.evojoint.gui.run.GenerationPoint;


import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.scene.Scene;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.layout.StackPane;
import javafx.stage.Stage;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The charts of long runs and long trainings: generations appended, the curve thinned, log axes in decades. */
@ExtendWith(ApplicationExtension.class)
class RunChartsTest {

    private final ObservableList<GenerationPoint> generations = FXCollections.observableArrayList();
    private final ObservableList<EpochPoint> epochs = FXCollections.observableArrayList();
    private RunCharts charts;

    @Start
    void start(Stage stage) {
        charts = new RunCharts(generations, epochs);
        stage.setScene(new Scene(new StackPane(charts.node()), 1000, 500));
        stage.show();
    }

    private static GenerationPoint point(int g) {
        return new GenerationPoint(g, 0.5 + g * 0.001, 0.4, Math.pow(10, -2 - g / 100.0), 5, 40 + g % 7, 4.5, 38);
    }

    @Test
    void twoHundredGenerationsAreAppended(FxRobot robot) {
        for (int g = 0; g < 60; g++) { // as a run posts them: one at a time, a pulse between
            GenerationPoint p = point(g);
            robot.interact(() -> generations.add(p));
        }
        long[] nanos = new long[1];
        robot.interact(() -> { // then the cost of one more generation on long charts: append and lay out
            long t0 = System.nanoTime();
            for (int g = 60; g < 200; g++) {
                generations.add(point(g));
                charts.node().getParent().layout();
            }
            nanos[0] = System.nanoTime() - t0;
        });
        WaitForAsyncUtils.waitForFxEvents();
        System.out.printf("run charts: %.2f ms per generation appended and laid out, 60 to 200 generations%n",
                nanos[0] / 1e6 / 140);

        assertThat(charts.fitnessChart().getData()).allSatisfy(s -> assertThat(s.getData()).hasSize(200));
        assertThat(charts.hiddenChart().getData()).allSatisfy(s -> assertThat(s.getData()).hasSize(200));
        assertThat(charts.linksChart().getData().get(0).getData().get(199).getYValue().intValue())
                .isEqualTo(40 + 199 % 7);
        NumberAxis y = (NumberAxis) charts.errorChart().getYAxis();
        assertThat(y.getLowerBound()).isEqualTo(-4); // 1e-2 down to 10^-3.99
        assertThat(y.getUpperBound()).isEqualTo(-2);

        robot.interact(() -> generations.setAll(point(0))); // a new run: drawn anew
        assertThat(charts.fitnessChart().getData().get(0).getData()).hasSize(1);
    }

    @Test
    void aLongTrainingIsThinnedToEvenlySpacedEpochs(FxRobot robot) {
        List<EpochPoint> batch = new ArrayList<>();
        for (int e = 0; e < 20_000; e++) {
            batch.add(new EpochPoint(e, 100.0 / (1 + e)));
            if (batch.size() == 1000) { // the model posts epochs in batches
                List<EpochPoint> b = List.copyOf(batch);
                robot.interact(() -> epochs.addAll(b));
                batch.clear();
            }
        }
        WaitForAsyncUtils.waitForFxEvents();

        List<XYChart.Data<Number, Number>> data = charts.curveChart().getData().get(0).getData();
        assertThat(data.size()).isBetween(RunCharts.MAX_CURVE_POINTS / 2, RunCharts.MAX_CURVE_POINTS);
        int stride = data.get(1).getXValue().intValue() - data.get(0).getXValue().intValue();
        assertThat(data.get(0).getXValue().intValue()).isZero();
        for (int i = 1; i < data.size(); i++) {
            assertThat(data.get(i).getXValue().intValue() - data.get(i - 1).getXValue().intValue()).isEqualTo(stride);
        }
        assertThat(data.get(data.size() - 1).getXValue().intValue()).isGreaterThan(20_000 - stride);
        NumberAxis y = (NumberAxis) charts.curveChart().getYAxis();
        assertThat(y.getUpperBound()).isEqualTo(2);   // SSE 100
        assertThat(y.getLowerBound()).isEqualTo(-3);  // SSE 0.005

        robot.interact(() -> epochs.setAll(new EpochPoint(0, 5))); // the next individual's training
        assertThat(charts.curveChart().getData().get(0).getData()).hasSize(1);
    }
}
