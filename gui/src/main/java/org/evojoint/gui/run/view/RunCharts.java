package org.evojoint.gui.run.view;

import org.evojoint.gui.run.EpochPoint;
import org.evojoint.gui.run.GenerationPoint;
import org.evojoint.gui.run.RunViewModel;

import java.util.ArrayList;
import java.util.List;
import java.util.function.ToDoubleFunction;

import javafx.collections.ListChangeListener;
import javafx.collections.ObservableList;
import javafx.scene.Node;
import javafx.scene.chart.LineChart;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.layout.ColumnConstraints;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.Priority;
import javafx.scene.layout.RowConstraints;
import javafx.util.StringConverter;

/**
 * The run view's charts, fed by a {@link RunViewModel}'s lists: per generation the best and mean fitness, the best
 * validation MSE (log scale), the hidden nodes and the links of the best and of the mean; and the training SSE per
 * epoch of the individual being trained (log scale). Symbols and animation are off, generation points are appended
 * rather than redrawn, and the training curve is thinned to at most {@value #MAX_CURVE_POINTS} points, so that long
 * runs and long trainings stay cheap to draw.
 */
final class RunCharts {

    static final int MAX_CURVE_POINTS = 400;

    private final ObservableList<GenerationPoint> generations;
    private final ObservableList<EpochPoint> epochs;
    private final GridPane grid = new GridPane();
    private final LineChart<Number, Number> fitness;
    private final LineChart<Number, Number> error;
    private final LineChart<Number, Number> hidden;
    private final LineChart<Number, Number> links;
    private final LineChart<Number, Number> curve;
    private final List<Plot> plots = new ArrayList<>();
    private final LogScale errorScale;
    private final LogScale curveScale;
    private final XYChart.Series<Number, Number> curveSeries = new XYChart.Series<>();
    private double errorMin = Double.POSITIVE_INFINITY;
    private double errorMax = Double.NEGATIVE_INFINITY;
    private double curveMin = Double.POSITIVE_INFINITY;
    private double curveMax = Double.NEGATIVE_INFINITY;
    private int curveStride = 1;
    private int shownGenerations;

    /** One series of a per-generation chart: the value it plots of each point. */
    private record Plot(XYChart.Series<Number, Number> series, ToDoubleFunction<GenerationPoint> value) {
    }

    /** Charts of {@code generations} (one point each, in order) and of the training curve {@code epochs}. */
    RunCharts(ObservableList<GenerationPoint> generations, ObservableList<EpochPoint> epochs) {
        this.generations = generations;
        this.epochs = epochs;
        fitness = chart("fitness", "generation", "fitness", false);
        error = chart("validation-error", "generation", "MSE", true);
        hidden = chart("hidden", "generation", "hidden nodes", false);
        links = chart("links", "generation", "links", false);
        curve = chart("training-curve", "epoch", "training SSE", true);
        errorScale = new LogScale((NumberAxis) error.getYAxis());
        curveScale = new LogScale((NumberAxis) curve.getYAxis());
        fitness.setTitle("Fitness");
        error.setTitle("Best validation error");
        hidden.setTitle("Hidden nodes");
        links.setTitle("Links");
        curve.setTitle("Training of the individual being trained");
        plot(fitness, "best", GenerationPoint::bestFitness);
        plot(fitness, "mean", GenerationPoint::meanFitness);
        plot(error, "best validation MSE", p -> LogScale.of(p.bestValidationMse()));
        plot(hidden, "best", GenerationPoint::bestHidden);
        plot(hidden, "mean", GenerationPoint::meanHidden);
        plot(links, "best", GenerationPoint::bestLinks);
        plot(links, "mean", GenerationPoint::meanLinks);
        curveSeries.setName("training SSE");
        curve.getData().add(curveSeries);
        layout();
        generations.addListener((ListChangeListener<GenerationPoint>) this::generationsChanged);
        epochs.addListener((ListChangeListener<EpochPoint>) this::curveChanged);
        redrawGenerations();
        redrawCurve();
    }

    Node node() {
        return grid;
    }

    LineChart<Number, Number> fitnessChart() {
        return fitness;
    }

    LineChart<Number, Number> errorChart() {
        return error;
    }

    LineChart<Number, Number> hiddenChart() {
        return hidden;
    }

    LineChart<Number, Number> linksChart() {
        return links;
    }

    LineChart<Number, Number> curveChart() {
        return curve;
    }

    private void layout() {
        grid.setHgap(4);
        grid.setVgap(4);
        for (int c = 0; c < 3; c++) {
            ColumnConstraints cc = new ColumnConstraints();
            cc.setPercentWidth(100.0 / 3);
            cc.setHgrow(Priority.ALWAYS);
            grid.getColumnConstraints().add(cc);
        }
        for (int r = 0; r < 2; r++) {
            RowConstraints rc = new RowConstraints();
            rc.setPercentHeight(50);
            rc.setVgrow(Priority.ALWAYS);
            grid.getRowConstraints().add(rc);
        }
        grid.add(fitness, 0, 0);
        grid.add(error, 1, 0);
        grid.add(curve, 2, 0, 1, 2);
        grid.add(hidden, 0, 1);
        grid.add(links, 1, 1);
    }

    private static LineChart<Number, Number> chart(String id, String xLabel, String yLabel, boolean log) {
        NumberAxis x = new NumberAxis();
        x.setLabel(xLabel);
        x.setForceZeroInRange(false);
        x.setMinorTickVisible(false);
        x.setTickLabelFormatter(integers());
        NumberAxis y = new NumberAxis();
        y.setLabel(log ? yLabel + " (log)" : yLabel);
        y.setForceZeroInRange(false);
        LineChart<Number, Number> c = new LineChart<>(x, y);
        c.setId(id);
        c.setAnimated(false);
        c.setCreateSymbols(false);
        c.setHorizontalZeroLineVisible(!log); // log10 = 0 is the value 1, nothing special
        c.setMinSize(120, 100);
        c.setPrefSize(320, 200);
        return c;
    }

    /** Generations and epochs are whole numbers: a tick between two of them gets no label. */
    private static StringConverter<Number> integers() {
        return new StringConverter<>() {
            @Override
            public String toString(Number n) {
                double v = n.doubleValue();
                return Math.abs(v - Math.rint(v)) < 1e-9 ? Long.toString(Math.round(v)) : "";
            }

            @Override
            public Number fromString(String s) {
                return s.isEmpty() ? null : Long.parseLong(s);
            }
        };
    }

    private void plot(LineChart<Number, Number> chart, String name, ToDoubleFunction<GenerationPoint> value) {
        XYChart.Series<Number, Number> s = new XYChart.Series<>();
        s.setName(name);
        chart.getData().add(s);
        plots.add(new Plot(s, value));
    }

    /** New generations are appended; anything else (a new run, a run read anew) redraws. */
    private void generationsChanged(ListChangeListener.Change<? extends GenerationPoint> c) {
        boolean removed = false;
        while (c.next()) {
            removed |= c.wasRemoved() || c.wasPermutated() || c.wasUpdated();
        }
        if (removed || generations.size() < shownGenerations) {
            redrawGenerations();
        } else {
            append(generations.subList(shownGenerations, generations.size()));
        }
    }

    private void redrawGenerations() {
        plots.forEach(p -> p.series().getData().clear());
        shownGenerations = 0;
        errorMin = Double.POSITIVE_INFINITY;
        errorMax = Double.NEGATIVE_INFINITY;
        append(generations);
    }

    private void append(List<? extends GenerationPoint> points) {
        for (Plot p : plots) {
            List<XYChart.Data<Number, Number>> data = new ArrayList<>(points.size());
            for (GenerationPoint g : points) {
                data.add(new XYChart.Data<>(g.generation(), p.value().applyAsDouble(g)));
            }
            p.series().getData().addAll(data);
        }
        for (GenerationPoint g : points) {
            double e = LogScale.of(g.bestValidationMse());
            errorMin = Math.min(errorMin, e);
            errorMax = Math.max(errorMax, e);
        }
        shownGenerations += points.size();
        errorScale.fit(errorMin, errorMax);
    }

    /** Epochs are appended one stride apart; past {@value #MAX_CURVE_POINTS} points the stride doubles. */
    private void curveChanged(ListChangeListener.Change<? extends EpochPoint> c) {
        boolean removed = false;
        List<EpochPoint> added = new ArrayList<>();
        while (c.next()) {
            removed |= c.wasRemoved() || c.wasPermutated() || c.wasUpdated();
            if (c.wasAdded()) {
                added.addAll(c.getAddedSubList());
            }
        }
        if (removed) {
            redrawCurve();
        } else {
            appendCurve(added);
        }
    }

    private void redrawCurve() {
        curveSeries.getData().clear();
        curveStride = 1;
        curveMin = Double.POSITIVE_INFINITY;
        curveMax = Double.NEGATIVE_INFINITY;
        appendCurve(epochs);
    }

    private void appendCurve(List<? extends EpochPoint> points) {
        ObservableList<XYChart.Data<Number, Number>> data = curveSeries.getData();
        List<XYChart.Data<Number, Number>> add = new ArrayList<>();
        for (EpochPoint p : points) {
            double v = LogScale.of(p.sse());
            curveMin = Math.min(curveMin, v);
            curveMax = Math.max(curveMax, v);
            if (p.epoch() % curveStride == 0) {
                add.add(new XYChart.Data<>(p.epoch(), v));
            }
        }
        data.addAll(add);
        while (data.size() > MAX_CURVE_POINTS) {
            curveStride *= 2;
            int stride = curveStride;
            data.removeIf(d -> d.getXValue().intValue() % stride != 0);
        }
        curveScale.fit(curveMin, curveMax);
    }
}
