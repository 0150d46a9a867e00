package org.evojoint.gui.genome;

import javafx.geometry.Point2D;
import javafx.geometry.VPos;
import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.layout.Region;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;
import javafx.scene.text.TextAlignment;

import org.evojoint.network.NodeRole;

/**
 * The network drawn on one canvas: links first, weakest to strongest, their width growing with {@code |weight|}
 * and their colour from pale to saturated blue (positive) or red (negative); then the nodes, coloured by their
 * activation as on the genome grid's diagonal, each with its name and function. Links between nodes of one
 * column (outputs feeding outputs) bow to the right.
 */
public final class NetworkGraphCanvas extends Region {

    public static final Color POSITIVE = Color.web("#2166ac");
    public static final Color NEGATIVE = Color.web("#b2182b");
    private static final Color FAINT = Color.web("#e3e3e3");
    private static final double LEFT = 60, RIGHT = 90, MARGIN_Y = 24;

    private final NetworkGraphViewModel model;
    private final Canvas canvas = new Canvas();
    private double radius;
    private int hovered = -1;

    public NetworkGraphCanvas(NetworkGraphViewModel model) {
        this.model = model;
        getChildren().add(canvas);
        setMinSize(100, 100);
        setPrefSize(700, 500);
        model.graphProperty().addListener((o, was, now) -> {
            hovered = -1;
            draw();
        });
        canvas.setOnMouseMoved(e -> hover(e.getX(), e.getY()));
        canvas.setOnMouseExited(e -> hover(-1e9, -1e9));
    }

    @Override
    protected void layoutChildren() {
        canvas.setWidth(Math.max(1, getWidth()));
        canvas.setHeight(Math.max(1, getHeight()));
        draw();
    }

    public Canvas canvas() {
        return canvas;
    }

    /** The centre of {@code node} in canvas coordinates. */
    public Point2D position(NetworkGraph.GraphNode node) {
        double w = canvas.getWidth() - LEFT - RIGHT, h = canvas.getHeight() - 2 * MARGIN_Y;
        return new Point2D(LEFT + node.x() * w, MARGIN_Y + node.y() * h);
    }

    /** The stroke colour of a link of weight {@code weight} and strength {@code strength}. */
    public static Color linkColor(double weight, double strength) {
        return FAINT.interpolate(weight < 0 ? NEGATIVE : POSITIVE, 0.3 + 0.7 * strength);
    }

    /** The stroke width of a link of strength {@code strength} in a graph of few links. */
    public static double linkWidth(double strength) {
        return linkWidth(strength, 0);
    }

    /** The stroke width of a link of strength {@code strength} among {@code links}: thinner in dense graphs. */
    static double linkWidth(double strength, int links) {
        double widest = Math.max(1.5, Math.min(5.4, 300.0 / Math.max(1, links)));
        return 0.6 + widest * strength;
    }

    private void hover(double x, double y) {
        NetworkGraph g = model.graphProperty().get();
        int found = -1;
        if (g != null) {
            for (NetworkGraph.GraphNode n : g.nodes()) {
                if (position(n).distance(x, y) <= radius + 2) {
                    found = n.node();
                }
            }
        }
        if (found != hovered) {
            hovered = found;
            model.hover(found);
            draw();
        }
    }

    private void draw() {
        GraphicsContext gc = canvas.getGraphicsContext2D();
        gc.setFill(GridColors.BACKGROUND);
        gc.fillRect(0, 0, canvas.getWidth(), canvas.getHeight());
        NetworkGraph g = model.graphProperty().get();
        if (g == null) {
            return;
        }
        int tallest = 1;
        int[] perColumn = new int[g.columns()];
        for (NetworkGraph.GraphNode n : g.nodes()) {
            tallest = Math.max(tallest, ++perColumn[n.column()]);
        }
        double gapY = (canvas.getHeight() - 2 * MARGIN_Y) / (tallest + 1);
        double gapX = (canvas.getWidth() - LEFT - RIGHT) / Math.max(1, g.columns() - 1);
        radius = Math.max(4, Math.min(14, Math.min(gapY, gapX) * 0.3));
        for (NetworkGraph.GraphLink l : g.linksByStrength()) {
            Point2D a = position(g.nodes().get(l.from())), b = position(g.nodes().get(l.to()));
            gc.setStroke(linkColor(l.weight(), l.strength()));
            gc.setLineWidth(linkWidth(l.strength(), g.links().size()));
            if (g.nodes().get(l.from()).column() == g.nodes().get(l.to()).column()) {
                double bow = 0.35 * Math.abs(b.getY() - a.getY()) + radius;
                gc.beginPath();
                gc.moveTo(a.getX(), a.getY());
                gc.quadraticCurveTo(a.getX() + bow, (a.getY() + b.getY()) / 2, b.getX(), b.getY());
                gc.stroke();
            } else {
                gc.strokeLine(a.getX(), a.getY(), b.getX(), b.getY());
            }
        }
        Font font = Font.font(Math.max(9, Math.min(12, radius)));
        gc.setFont(font);
        gc.setTextBaseline(VPos.CENTER);
        for (NetworkGraph.GraphNode n : g.nodes()) {
            drawNode(gc, n);
        }
    }

    private void drawNode(GraphicsContext gc, NetworkGraph.GraphNode n) {
        Point2D p = position(n);
        Color fill = n.role() == NodeRole.INPUT ? GridColors.INPUT
                : GridColors.activation(NodeLabels.activationIndex(n.activation()));
        gc.setFill(fill);
        gc.fillOval(p.getX() - radius, p.getY() - radius, 2 * radius, 2 * radius);
        gc.setStroke(n.node() == hovered ? GridColors.HOVER : GridColors.BLOCK_LINE);
        gc.setLineWidth(n.node() == hovered ? 2.5 : 1);
        gc.strokeOval(p.getX() - radius, p.getY() - radius, 2 * radius, 2 * radius);
        gc.setFill(Color.BLACK);
        String text = n.activation() == null ? n.label() : n.label() + " " + n.activation().label();
        switch (n.role()) {
            case INPUT:
                gc.setTextAlign(TextAlignment.RIGHT);
                gc.fillText(text, p.getX() - radius - 4, p.getY());
                break;
            case OUTPUT:
                gc.setTextAlign(TextAlignment.LEFT);
                gc.fillText(n.label(), p.getX() + radius + 4, p.getY() - 6);
                gc.fillText(n.activation().label(), p.getX() + radius + 4, p.getY() + 7);
                break;
            default:
                gc.setTextAlign(TextAlignment.CENTER);
                gc.fillText(n.label(), p.getX(), p.getY() - radius - 7);
                gc.fillText(n.activation().label(), p.getX(), p.getY() + radius + 7);
        }
    }
}
