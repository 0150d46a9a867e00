package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.geometry.Point2D;
import javafx.scene.Scene;
import javafx.scene.control.Label;
import javafx.scene.image.WritableImage;
import javafx.scene.layout.GridPane;
import javafx.scene.paint.Color;
import javafx.stage.Stage;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.fx.PngSnapshots;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.workspace.Workspace;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The genome view headless: the grid of an evolved member drawn cell by cell, the hover line, a big genome. */
@ExtendWith(ApplicationExtension.class)
class GenomeGridPaneTest {

    private Workspace workspace;
    private GenomeGridPane pane;

    @Start
    void start(Stage stage) {
        workspace = new Workspace(UiThread.sameThread(), Background.inline());
        pane = new GenomeGridPane(workspace);
        stage.setScene(new Scene((javafx.scene.Parent) pane.node(), 1000, 760));
        stage.show();
    }

    @Test
    void anEvolvedMembersCellsAreDrawnInTheirStatesColours(FxRobot robot) {
        ShownMember best = Evolved.best();
        robot.interact(() -> workspace.memberProperty().set(best));
        WaitForAsyncUtils.waitForFxEvents();
        GenomeGrid grid = pane.model().gridProperty().get();

        WritableImage[] shot = new WritableImage[2];
        robot.interact(() -> {
            shot[0] = pane.canvas().canvas().snapshot(null, null);
            shot[1] = pane.node().snapshot(null, null);
        });
        PngSnapshots.save(shot[1], "genome-grid");

        int checked = 0;
        for (int row = 0; row < grid.size(); row++) {
            for (int col = 0; col <= row; col++) {
                GridCell c = grid.cell(row, col);
                Color expected = GridColors.fill(c);
                if (expected == null || c.kind() == GridCell.Kind.NODE) {
                    continue; // node cells carry their index as text
                }
                Point2D p = pane.canvas().cellCenter(row, col);
                Color seen = shot[0].getPixelReader().getColor((int) p.getX(), (int) p.getY());
                assertThat(distance(seen, expected)).as("%s", grid.describe(row, col)).isLessThan(0.02);
                checked++;
            }
        }
        assertThat(checked).isGreaterThan(50);
        assertThat(robot.lookup("#genome-title").queryAs(Label.class).getText())
                .startsWith("Genome of generation 0, rank 1: ");
        assertThat(robot.lookup("#genome-learn-genes").queryAs(GridPane.class).getChildren()).isNotEmpty();
    }

    @Test
    void aLinkTheDecoderDropsIsDrawnPaleAndOneItKeepsDark(FxRobot robot) {
        robot.interact(() -> workspace.memberProperty().set(Genomes.member(Genomes.SMALL, Genomes.handBuilt(), 1)));
        WaitForAsyncUtils.waitForFxEvents();
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = pane.canvas().canvas().snapshot(null, null));

        Point2D kept = pane.canvas().cellCenter(4, 0), dropped = pane.canvas().cellCenter(5, 1);

        assertThat(distance(shot[0].getPixelReader().getColor((int) kept.getX(), (int) kept.getY()), GridColors.LINK_ON))
                .isLessThan(0.02);
        Color pale = shot[0].getPixelReader().getColor((int) dropped.getX(), (int) dropped.getY());
        assertThat(distance(pale, GridColors.dim(GridColors.LINK_ON))).isLessThan(0.02);
        assertThat(pale.getBrightness()).isGreaterThan(GridColors.LINK_ON.getBrightness() + 0.1);
    }

    @Test
    void hoveringACellNamesIt(FxRobot robot) {
        robot.interact(() -> workspace.memberProperty().set(Genomes.member(Genomes.SMALL, Genomes.handBuilt(), 1)));
        WaitForAsyncUtils.waitForFxEvents();
        Point2D p = pane.canvas().cellCenter(5, 1);

        robot.moveTo(pane.canvas().overlay().localToScreen(p.getX(), p.getY()));
        WaitForAsyncUtils.waitForFxEvents();

        assertThat(robot.lookup("#genome-status").queryAs(Label.class).getText())
                .contains("ix (node 1) -> h2 (node 5)", "intron");
    }

    @Test
    void aGenomeOfFortyEightHiddenNodesFitsTheView(FxRobot robot) {
        ShownMember big = Genomes.randomMember(new org.evojoint.genome.GenomeLayout(4, 4,
                org.evojoint.config.EvolutionConfig.builder().maxHidden(48).build(),
                org.evojoint.config.TrainingConfig.DEFAULT), 9, 0.1);
        robot.interact(() -> workspace.memberProperty().set(big));
        WaitForAsyncUtils.waitForFxEvents();

        GenomeGridCanvas canvas = pane.canvas();
        Point2D last = canvas.cellCenter(55, 55);

        assertThat(canvas.cellSize()).isGreaterThanOrEqualTo(4);
        assertThat(last.getX()).isLessThan(canvas.getWidth());
        assertThat(last.getY()).isLessThan(canvas.getHeight());
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = pane.node().snapshot(null, null));
        PngSnapshots.save(shot[0], "genome-grid-48-hidden");
    }

    /** Hundreds of hidden nodes make cells of a few pixels, drawn as an image: each still has its state's colour. */
    @Test
    void smallCellsOfThreeHundredHiddenNodesKeepTheirColours(FxRobot robot) {
        ShownMember big = Genomes.randomMember(new org.evojoint.genome.GenomeLayout(4, 4,
                org.evojoint.config.EvolutionConfig.builder().maxHidden(300).build(),
                org.evojoint.config.TrainingConfig.DEFAULT), 5, 0.05);
        robot.interact(() -> workspace.memberProperty().set(big));
        WaitForAsyncUtils.waitForFxEvents();
        GenomeGrid grid = pane.model().gridProperty().get();
        WritableImage[] shot = new WritableImage[1];
        robot.interact(() -> shot[0] = pane.canvas().canvas().snapshot(null, null));

        assertThat(pane.canvas().cellSize()).isLessThan(5);
        int checked = 0;
        for (int row = 0; row < grid.size(); row += 7) {
            for (int col = 0; col <= row; col += 5) {
                Color expected = GridColors.fill(grid.cell(row, col));
                if (expected == null || nextToABlockLine(grid, row) || nextToABlockLine(grid, col)) {
                    continue; // the lines between blocks cover most of a cell this small
                }
                Point2D p = pane.canvas().cellCenter(row, col);
                Color seen = shot[0].getPixelReader().getColor((int) p.getX(), (int) p.getY());
                assertThat(distance(seen, expected)).as("%s", grid.describe(row, col)).isLessThan(0.02);
                checked++;
            }
        }
        assertThat(checked).isGreaterThan(1000);
    }

    private static boolean nextToABlockLine(GenomeGrid g, int k) {
        int hidden = g.inputCount(), outputs = g.size() - g.outputCount();
        return k == 0 || k == g.size() - 1 || Math.abs(k - hidden) <= 1 || Math.abs(k - outputs) <= 1;
    }

    private static double distance(Color a, Color b) {
        return Math.max(Math.abs(a.getRed() - b.getRed()), Math.max(Math.abs(a.getGreen() - b.getGreen()),
                Math.abs(a.getBlue() - b.getBlue())));
    }
}
