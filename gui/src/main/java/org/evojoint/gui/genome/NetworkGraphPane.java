package org.evojoint.gui.genome;

import javafx.geometry.Insets;
import javafx.scene.Node;
import javafx.scene.control.Label;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.FlowPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;
import javafx.scene.paint.Color;
import javafx.scene.shape.Circle;
import javafx.scene.shape.Line;

import org.evojoint.gui.workspace.Workspace;

/**
 * The network view: the selected member's network (or the shown net's) as a graph, with a legend of link and
 * node colours and a status line describing the hovered node (function, bias, incoming weights).
 */
public final class NetworkGraphPane {

    private final NetworkGraphViewModel model;
    private final NetworkGraphCanvas canvas;
    private final BorderPane root = new BorderPane();

    public NetworkGraphPane(Workspace workspace) {
        this.model = new NetworkGraphViewModel(workspace.memberProperty(), workspace.netProperty());
        this.canvas = new NetworkGraphCanvas(model);
        Label title = new Label();
        title.setId("graph-title");
        title.setWrapText(true);
        title.textProperty().bind(model.titleProperty());
        Label status = new Label();
        status.setId("graph-status");
        status.setMinHeight(20);
        status.textProperty().bind(model.statusProperty());
        root.setTop(title);
        root.setCenter(canvas);
        root.setBottom(new VBox(4, legend(), status));
        root.setPadding(new Insets(8));
        Clipping.clipToBounds(root);
        BorderPane.setMargin(title, new Insets(0, 0, 6, 0));
    }

    public Node node() {
        return root;
    }

    public NetworkGraphViewModel model() {
        return model;
    }

    public NetworkGraphCanvas canvas() {
        return canvas;
    }

    private static Node legend() {
        FlowPane p = new FlowPane(14, 4);
        p.getChildren().addAll(
                line(NetworkGraphCanvas.linkColor(1, 1), NetworkGraphCanvas.linkWidth(1), "positive weight"),
                line(NetworkGraphCanvas.linkColor(-1, 1), NetworkGraphCanvas.linkWidth(1), "negative weight"),
                line(NetworkGraphCanvas.linkColor(1, 0.1), NetworkGraphCanvas.linkWidth(0.1), "weak link"),
                dot(GridColors.INPUT, "input"),
                dot(GridColors.activation(1), "logistic"),
                dot(GridColors.activation(2), "tanh"),
                dot(GridColors.activation(3), "identity"));
        Label how = new Label("width and saturation grow with |weight| up to its 90th percentile (gains folded, as in"
                + " a net file); columns: inputs, hidden nodes by depth, outputs");
        how.setWrapText(true);
        return new VBox(4, p, how);
    }

    private static Node line(Color c, double width, String text) {
        Line l = new Line(0, 0, 22, 0);
        l.setStroke(c);
        l.setStrokeWidth(width);
        return new HBox(4, l, new Label(text));
    }

    private static Node dot(Color c, String text) {
        Circle d = new Circle(6, c);
        d.setStroke(GridColors.BLOCK_LINE);
        return new HBox(4, d, new Label(text));
    }
}
