package org.evojoint.gui.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.scene.Node;
import javafx.scene.Parent;
import javafx.scene.Scene;
import javafx.scene.chart.BarChart;
import javafx.scene.control.ChoiceBox;
import javafx.scene.control.TableView;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;

import org.evojoint.dataset.Pca;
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

/** The dataset view headless with the regular sample's dataset: the tables' rows and the chart's bars. */
@ExtendWith(ApplicationExtension.class)
class DatasetPaneTest {

    private Workspace workspace;
    private DatasetPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        pane = new DatasetPane(workspace);
        stage.setScene(new Scene((Parent) pane.node(), 1180, 620));
        stage.show();
    }

    @Test
    @SuppressWarnings("unchecked")
    void theRegularSamplesCountsPcaAndContributionsAreShown(FxRobot robot) {
        robot.interact(() -> workspace.datasetProperty().set(RegularSample.dataset()));
        WaitForAsyncUtils.waitForFxEvents();
        Pca expected = Pca.of(RegularSample.dataset().dataset().all());

        TableView<SplitCounts> counts = robot.lookup("#dataset-counts").queryAs(TableView.class);
        TableView<PcaRow> pca = robot.lookup("#dataset-pca").queryAs(TableView.class);
        BarChart<String, Number> chart = robot.lookup("#dataset-contributions").queryAs(BarChart.class);

        assertThat(counts.getItems()).extracting(SplitCounts::patterns).containsExactly(1000, 500, 1000, 2500);
        assertThat(pca.getItems()).hasSize(4);
        assertThat(cellText(robot, pca, 0, 2)).isEqualTo(pca.getItems().get(0).contributionText());
        assertThat(robot.lookup(".table-row-cell").queryAll().size()).isGreaterThanOrEqualTo(8);
        assertThat(chart.getData().get(0).getData()).extracting(d -> d.getYValue().doubleValue())
                .containsExactly(expected.contributions()[0], expected.contributions()[1], expected.contributions()[2],
                        expected.contributions()[3]);
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = pane.node().snapshot(null, null));
        PngSnapshots.save(shot[0], "dataset-view");

        ChoiceBox<PatternChoice> choice = robot.lookup("#dataset-patterns").queryAs(ChoiceBox.class);
        robot.interact(() -> choice.setValue(PatternChoice.TEST));
        WaitForAsyncUtils.waitForFxEvents();
        assertThat(pane.model().pcaProperty().get().patterns()).isEqualTo(1000);
        assertThat(chart.getData().get(0).getData()).hasSize(4);
    }

    /** The text the table shows in row {@code row}, column {@code column}. */
    private static String cellText(FxRobot robot, TableView<?> table, int row, int column) {
        String header = table.getColumns().get(column).getText();
        for (Node n : robot.from(table).lookup(".table-cell").queryAll()) {
            javafx.scene.control.TableCell<?, ?> cell = (javafx.scene.control.TableCell<?, ?>) n;
            if (cell.getTableColumn() != null && cell.getTableColumn().getText().equals(header) && cell.getIndex() == row) {
                return cell.getText();
            }
        }
        return null;
    }
}
