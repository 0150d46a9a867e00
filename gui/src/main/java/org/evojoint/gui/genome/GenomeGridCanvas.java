package org.evojoint.gui.genome;

import javafx.geometry.Point2D;
import javafx.geometry.VPos;
import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.WritableImage;
import javafx.scene.layout.Region;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;
import javafx.scene.text.Text;
import javafx.scene.text.TextAlignment;

/**
 * The Miller matrix drawn on one canvas (a few thousand cells for 40 and more hidden nodes cost one redraw, not a
 * scene node each): row labels on the left, column labels on top, the input, hidden and output blocks separated
 * by darker lines. The hovered cell is outlined on a second, transparent canvas above, so that moving the pointer
 * redraws one outline, not the grid. The canvases fill the region and redraw when it is resized.
 */
public final class GenomeGridCanvas extends Region {

    private static final double PAD = 4;
    /** Cells below this side (pixels) have no borders and are drawn as an image. */
    private static final double SMALL_CELL = 5;

    private final GenomeGridViewModel model;
    private final Canvas canvas = new Canvas();
    private final Canvas overlay = new Canvas();
    private double left, top, cell;
    private int hoverRow = -1, hoverColumn = -1;

    public GenomeGridCanvas(GenomeGridViewModel model) {
        this.model = model;
        getChildren().addAll(canvas, overlay);
        setMinSize(100, 100);
        setPrefSize(640, 640);
        model.gridProperty().addListener((o, was, now) -> {
            hoverRow = -1;
            draw();
        });
        overlay.setOnMouseMoved(e -> hover(e.getX(), e.getY()));
        overlay.setOnMouseExited(e -> {
            hoverRow = -1;
            model.clearHover();
            drawHover();
        });
    }

    @Override
    protected void layoutChildren() {
        for (Canvas c : new Canvas[] {canvas, overlay}) {
            c.setWidth(Math.max(1, getWidth()));
            c.setHeight(Math.max(1, getHeight()));
        }
        draw();
    }

    /** The grid's canvas, for tests that read its pixels. */
    public Canvas canvas() {
        return canvas;
    }

    /** The transparent canvas above the grid that takes the pointer and outlines the hovered cell. */
    public Canvas overlay() {
        return overlay;
    }

    /** The centre of cell {@code row}, {@code column} in canvas coordinates, as last drawn. */
    public Point2D cellCenter(int row, int column) {
        return new Point2D(left + (column + 0.5) * cell, top + (row + 0.5) * cell);
    }

    /** The side of a cell in pixels, as last drawn. */
    public double cellSize() {
        return cell;
    }

    private void hover(double x, double y) {
        GenomeGrid g = model.gridProperty().get();
        if (g == null || cell <= 0) {
            return;
        }
        int col = (int) Math.floor((x - left) / cell), row = (int) Math.floor((y - top) / cell);
        boolean inside = row >= 0 && col >= 0 && row < g.size() && col < g.size();
        if (!inside) {
            row = -1;
            col = -1;
        }
        if (row != hoverRow || col != hoverColumn) {
            hoverRow = row;
            hoverColumn = col;
            model.hover(row, col);
            drawHover();
        }
    }

    private void draw() {
        GraphicsContext gc = canvas.getGraphicsContext2D();
        double w = canvas.getWidth(), h = canvas.getHeight();
        gc.setFill(GridColors.BACKGROUND);
        gc.fillRect(0, 0, w, h);
        GenomeGrid g = model.gridProperty().get();
        if (g == null) {
            cell = 0;
            drawHover();
            return;
        }
        int n = g.size();
        double guess = Math.max(2, Math.min(w, h) / (n + 3));
        Font font = Font.font(Math.max(7, Math.min(12, guess * 0.8)));
        double labels = widestLabel(g, font) + 6;
        cell = Math.max(1, Math.floor(Math.min((w - labels - 2 * PAD) / n, (h - labels - 2 * PAD) / n)));
        left = PAD + labels;
        top = PAD + labels;
        drawCells(gc, g);
        drawLines(gc, g);
        drawLabels(gc, g, font);
        drawHover();
    }

    private void drawHover() {
        GraphicsContext gc = overlay.getGraphicsContext2D();
        gc.clearRect(0, 0, overlay.getWidth(), overlay.getHeight());
        if (hoverRow >= 0 && cell > 0) {
            gc.setStroke(GridColors.HOVER);
            gc.setLineWidth(2);
            gc.strokeRect(left + hoverColumn * cell, top + hoverRow * cell, cell, cell);
        }
    }

    private void drawCells(GraphicsContext gc, GenomeGrid g) {
        if (cell < SMALL_CELL) {
            drawCellsAsImage(gc, g);
            return;
        }
        int n = g.size();
        boolean text = cell >= 11;
        gc.setFont(Font.font(Math.min(12, cell * 0.7)));
        gc.setTextAlign(TextAlignment.CENTER);
        gc.setTextBaseline(VPos.CENTER);
        for (int row = 0; row < n; row++) {
            for (int col = 0; col <= row; col++) {
                GridCell c = g.cell(row, col);
                Color fill = GridColors.fill(c);
                if (fill == null) {
                    continue;
                }
                double x = left + col * cell, y = top + row * cell;
                gc.setFill(fill);
                gc.fillRect(x, y, cell, cell);
                if (text && c.kind() == GridCell.Kind.NODE) {
                    gc.setFill(c.expressed() ? Color.BLACK : Color.GRAY);
                    gc.fillText(String.valueOf(c.value()), x + cell / 2, y + cell / 2);
                }
            }
        }
    }

    /**
     * Small cells (hundreds of hidden nodes) as one pixel each of an {@code N x N} image scaled up without
     * smoothing: a thousand hidden nodes are half a million cells, too many for one fill command each.
     */
    private void drawCellsAsImage(GraphicsContext gc, GenomeGrid g) {
        int n = g.size();
        int[] argb = new int[n * n];
        int background = argb(GridColors.BACKGROUND);
        java.util.Arrays.fill(argb, background);
        for (int row = 0; row < n; row++) {
            for (int col = 0; col <= row; col++) {
                Color fill = GridColors.fill(g.cell(row, col));
                if (fill != null) {
                    argb[row * n + col] = argb(fill);
                }
            }
        }
        WritableImage image = new WritableImage(n, n);
        image.getPixelWriter().setPixels(0, 0, n, n, PixelFormat.getIntArgbInstance(), argb, 0, n);
        gc.setImageSmoothing(false);
        gc.drawImage(image, left, top, n * cell, n * cell);
    }

    private static int argb(Color c) {
        return (int) Math.round(c.getOpacity() * 255) << 24 | (int) Math.round(c.getRed() * 255) << 16
                | (int) Math.round(c.getGreen() * 255) << 8 | (int) Math.round(c.getBlue() * 255);
    }

    private void drawLines(GraphicsContext gc, GenomeGrid g) {
        int n = g.size();
        double size = n * cell;
        if (cell >= SMALL_CELL) {
            // cell borders around the cells that hold something; impossible links stay blank
            gc.setStroke(GridColors.GRID_LINE);
            gc.setLineWidth(1);
            for (int row = 0; row < n; row++) {
                for (int col = 0; col <= row; col++) {
                    if (GridColors.fill(g.cell(row, col)) != null) {
                        gc.strokeRect(Math.round(left + col * cell) + 0.5, Math.round(top + row * cell) + 0.5,
                                cell, cell);
                    }
                }
            }
        }
        gc.setStroke(GridColors.BLOCK_LINE);
        gc.setLineWidth(1.5);
        for (int k : new int[] {g.inputCount(), n - g.outputCount()}) {
            gc.strokeLine(left + k * cell, top, left + k * cell, top + size);
            gc.strokeLine(left, top + k * cell, left + size, top + k * cell);
        }
        gc.strokeRect(left, top, size, size);
    }

    private void drawLabels(GraphicsContext gc, GenomeGrid g, Font font) {
        int n = g.size();
        int every = (int) Math.ceil(font.getSize() * 1.1 / cell);
        gc.setFont(font);
        gc.setTextBaseline(VPos.CENTER);
        for (int k = 0; k < n; k++) {
            // when cells are smaller than the text, every few labels, counted from the start of each block
            int blockStart = k < g.inputCount() ? 0 : k < n - g.outputCount() ? g.inputCount() : n - g.outputCount();
            if ((k - blockStart) % every != 0) {
                continue;
            }
            gc.setFill(g.active(k) ? Color.BLACK : Color.GRAY);
            double mid = (k + 0.5) * cell;
            gc.setTextAlign(TextAlignment.RIGHT);
            gc.fillText(g.label(k), left - 4, top + mid);
            gc.save();
            gc.translate(left + mid, top - 4);
            gc.rotate(-90);
            gc.setTextAlign(TextAlignment.LEFT);
            gc.fillText(g.label(k), 0, 0);
            gc.restore();
        }
    }

    private static double widestLabel(GenomeGrid g, Font font) {
        Text t = new Text();
        t.setFont(font);
        double widest = 0;
        for (int k = 0; k < g.size(); k++) {
            t.setText(g.label(k));
            widest = Math.max(widest, t.getLayoutBounds().getWidth());
        }
        return widest;
    }
}
