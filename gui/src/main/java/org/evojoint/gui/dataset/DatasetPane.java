package org.evojoint.gui.dataset;

import java.util.function.Function;

import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.collections.ListChangeListener;
import javafx.geometry.Insets;
import javafx.geometry.Pos;
import javafx.scene.Node;
import javafx.scene.chart.BarChart;
import javafx.scene.chart.CategoryAxis;
import javafx.scene.chart.NumberAxis;
import javafx.scene.chart.XYChart;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.Label;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;

import org.evojoint.gui.workspace.Workspace;

/**
 * The dataset view: counts per split, the PCA of the chosen patterns as a table (eigenvalue, contribution, angle
 * to the identity, eigenvector) and a bar chart of the contributions, with the variances of the contributions.
 */
public final class DatasetPane {

    private final DatasetViewModel model;
    private final BorderPane root = new BorderPane();
    private final TableView<SplitCounts> counts = new TableView<>();
    private final TableView<PcaRow> components = new TableView<>();
    private final XYChart.Series<String, Number> contributions = new XYChart.Series<>();

    public DatasetPane(Workspace workspace) {
        this.model = new DatasetViewModel(workspace.datasetProperty(), workspace.ui(), workspace.background());
        Label title = new Label();
        title.setId("dataset-title");
        title.setWrapText(true);
        title.textProperty().bind(model.titleProperty());
        ChoiceBox<PatternChoice> choice = new ChoiceBox<>();
        choice.setId("dataset-patterns");
        choice.getItems().setAll(PatternChoice.values());
        choice.valueProperty().bindBidirectional(model.patternsProperty());
        Label summary = new Label();
        summary.setId("dataset-summary");
        summary.setWrapText(true);
        summary.textProperty().bind(model.summaryProperty());
        Label message = new Label();
        message.setId("dataset-message");
        message.textProperty().bind(model.messageProperty());

        countsTable();
        componentsTable();
        BarChart<String, Number> chart = chart();

        HBox pcaHeading = new HBox(8, heading("PCA of the inputs of"), choice, message);
        pcaHeading.setAlignment(Pos.CENTER_LEFT);
        VBox left = new VBox(8, heading("Patterns per split"), counts, pcaHeading, components, summary);
        root.setTop(title);
        root.setCenter(left);
        root.setRight(chart);
        root.setPadding(new Insets(8));
        BorderPane.setMargin(title, new Insets(0, 0, 8, 0));
        BorderPane.setMargin(chart, new Insets(0, 0, 0, 10));
    }

    public Node node() {
        return root;
    }

    public DatasetViewModel model() {
        return model;
    }

    private void countsTable() {
        counts.setId("dataset-counts");
        counts.setItems(model.counts());
        counts.getColumns().add(column("split", SplitCounts::split));
        counts.getColumns().add(number("patterns", SplitCounts::patterns));
        counts.getColumns().add(number("valid", SplitCounts::valid));
        counts.getColumns().add(number("invalid", SplitCounts::invalid));
        counts.getColumns().add(column("invalid share", SplitCounts::invalidShareText));
        counts.getColumns().add(number("excluded", SplitCounts::excluded));
        counts.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        counts.setFixedCellSize(24);
        counts.setPrefHeight(24 * 5 + 4);
        counts.setMinHeight(24 * 5 + 4);
        counts.setMaxHeight(24 * 5 + 4);
    }

    private void componentsTable() {
        components.setId("dataset-pca");
        components.setItems(model.components());
        components.getColumns().add(width(number("component", PcaRow::component), 85));
        components.getColumns().add(width(column("eigenvalue", PcaRow::eigenvalueText), 95));
        components.getColumns().add(width(column("contribution", PcaRow::contributionText), 95));
        components.getColumns().add(width(column("to identity (deg)", PcaRow::angleText), 130));
        components.getColumns().add(width(column("eigenvector (w, x, y, z)", PcaRow::eigenvectorText), 320));
        components.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        components.setFixedCellSize(24);
        components.setPrefHeight(24 * 5 + 4);
        components.setMinHeight(24 * 5 + 4);
        components.setMaxHeight(24 * 5 + 4);
        components.setPlaceholder(new Label("no PCA"));
    }

    private BarChart<String, Number> chart() {
        CategoryAxis x = new CategoryAxis();
        x.setLabel("principal component");
        NumberAxis y = new NumberAxis(0, 100, 10);
        y.setLabel("contribution (%)");
        BarChart<String, Number> chart = new BarChart<>(x, y);
        chart.setId("dataset-contributions");
        chart.setTitle("Contributions of the components");
        chart.setLegendVisible(false);
        chart.setAnimated(false);
        chart.setPrefWidth(360);
        chart.getData().add(contributions);
        model.components().addListener((ListChangeListener<PcaRow>) c -> {
            contributions.getData().clear();
            for (PcaRow r : model.components()) {
                contributions.getData().add(new XYChart.Data<>(String.valueOf(r.component()), r.contribution()));
            }
        });
        return chart;
    }

    private static <R, T> TableColumn<R, T> width(TableColumn<R, T> c, double width) {
        c.setPrefWidth(width);
        c.setMinWidth(width * 0.8);
        return c;
    }

    private static Label heading(String text) {
        Label l = new Label(text);
        l.setStyle("-fx-font-weight: bold");
        return l;
    }

    private static <R> TableColumn<R, String> column(String name, Function<R, String> value) {
        TableColumn<R, String> c = new TableColumn<>(name);
        c.setCellValueFactory(f -> new ReadOnlyStringWrapper(value.apply(f.getValue())));
        c.setSortable(false);
        return c;
    }

    private static <R> TableColumn<R, Number> number(String name, Function<R, Number> value) {
        TableColumn<R, Number> c = new TableColumn<>(name);
        c.setCellValueFactory(f -> new ReadOnlyObjectWrapper<>(value.apply(f.getValue())));
        c.setSortable(false);
        return c;
    }
}
