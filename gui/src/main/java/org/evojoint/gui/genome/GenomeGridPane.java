package org.evojoint.gui.genome;

import javafx.geometry.Insets;
import javafx.scene.Node;
import javafx.scene.control.Label;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.FlowPane;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;
import javafx.scene.paint.Color;
import javafx.scene.shape.Rectangle;

import org.evojoint.gui.workspace.Workspace;

/**
 * The genome view: the selected member's Miller-matrix grid with its title, the learn genes beside it, a legend
 * and a status line naming the hovered cell (nodes, bit, on or off, expressed or intron).
 */
public final class GenomeGridPane {

    private final GenomeGridViewModel model;
    private final BorderPane root = new BorderPane();
    private final GenomeGridCanvas canvas;
    private final GridPane genes = new GridPane();

    public GenomeGridPane(Workspace workspace) {
        this.model = new GenomeGridViewModel(workspace.memberProperty());
        this.canvas = new GenomeGridCanvas(model);
        Label title = new Label();
        title.setId("genome-title");
        title.setWrapText(true);
        title.textProperty().bind(model.titleProperty());
        Label status = new Label();
        status.setId("genome-status");
        status.textProperty().bind(model.statusProperty());
        status.setMinHeight(20);
        genes.setId("genome-learn-genes");
        genes.setHgap(8);
        genes.setVgap(2);
        model.gridProperty().addListener((o, was, now) -> showGenes(now));
        showGenes(model.gridProperty().get());
        root.setTop(title);
        root.setCenter(canvas);
        root.setRight(genes);
        root.setBottom(new VBox(4, legend(), status));
        root.setPadding(new Insets(8));
        Clipping.clipToBounds(root);
        BorderPane.setMargin(title, new Insets(0, 0, 6, 0));
        BorderPane.setMargin(genes, new Insets(0, 0, 0, 10));
    }

    public Node node() {
        return root;
    }

    public GenomeGridViewModel model() {
        return model;
    }

    public GenomeGridCanvas canvas() {
        return canvas;
    }

    private void showGenes(GenomeGrid g) {
        genes.getChildren().clear();
        if (g == null) {
            return;
        }
        genes.addRow(0, bold("gene"), bold("bits"), bold("raw"), bold("value"));
        int row = 1;
        for (LearnGene gene : g.learnGenes()) {
            String bits = gene.evolves() ? gene.bit() + "-" + (gene.bit() + gene.bits() - 1) : "fixed";
            genes.addRow(row++, new Label(gene.name()), new Label(bits),
                    new Label(gene.evolves() ? String.valueOf(gene.raw()) : ""), new Label(gene.decoded()));
        }
    }

    private static Label bold(String text) {
        Label l = new Label(text);
        l.setStyle("-fx-font-weight: bold");
        return l;
    }

    private static Node legend() {
        FlowPane p = new FlowPane(14, 4);
        p.setId("genome-legend");
        p.getChildren().addAll(
                swatch(GridColors.LINK_ON, "link on"),
                swatch(GridColors.LINK_OFF, "link off"),
                swatch(GridColors.FIXED_LINK, "fixed link"),
                swatch(GridColors.dim(GridColors.LINK_ON), "intron (link on, not expressed)"),
                swatch(GridColors.dim(GridColors.LINK_OFF), "intron (off)"),
                swatch(GridColors.INPUT, "input"),
                swatch(GridColors.activation(1), "1 logistic"),
                swatch(GridColors.activation(2), "2 tanh"),
                swatch(GridColors.activation(3), "3 identity"),
                swatch(GridColors.activation(0), "0 not expressed"));
        Label how = new Label("rows: target node, columns: source node; blank: no link possible; pale: not in the"
                + " network");
        how.setWrapText(true);
        return new VBox(4, p, how);
    }

    private static Node swatch(Color c, String text) {
        Rectangle r = new Rectangle(12, 12, c);
        r.setStroke(GridColors.GRID_LINE);
        return new HBox(4, r, new Label(text));
    }
}
