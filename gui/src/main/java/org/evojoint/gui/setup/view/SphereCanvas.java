package org.evojoint.gui.setup.view;

import java.util.List;
import java.util.function.IntSupplier;

import javafx.beans.Observable;
import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.input.MouseButton;
import javafx.scene.layout.Region;
import javafx.scene.paint.Color;
import javafx.scene.paint.CycleMethod;
import javafx.scene.paint.RadialGradient;
import javafx.scene.paint.Stop;
import javafx.scene.text.Font;

import org.evojoint.gui.setup.BoundaryCurves;
import org.evojoint.gui.setup.SpherePreviewViewModel;
import org.evojoint.gui.setup.SphereProjection;
import org.evojoint.quaternion.Vec3;

/**
 * The sphere preview: an orthographic drawing of the unit sphere with the constraint's boundary, green dots over
 * its valid region, the polygon's numbered vertices, the centre (a cross) and the limb axis, the near hemisphere drawn solid and the far one
 * dashed and faint. Dragging turns the sphere; a click on it adds a polygon vertex there, after the vertex
 * selected in the table. All geometry comes from {@link SpherePreviewViewModel}.
 */
final class SphereCanvas extends Region {

    private static final Color BOUNDARY = Color.web("#d84315");
    private static final Color VERTEX = Color.web("#6a1b9a");
    private static final Color LIMB = Color.web("#1565c0");
    private static final Color CENTER = Color.web("#2e7d32");
    private static final Color GRID = Color.web("#90a4ae");
    private static final Color VALID = Color.web("#43a047", 0.55);
    /** A press that moves less than this many pixels before its release is a click, not a drag. */
    private static final double CLICK_SLOP = 4;

    private final SpherePreviewViewModel model;
    private final Canvas canvas = new Canvas();
    private double pressX, pressY, lastX, lastY;
    private boolean dragged;

    SphereCanvas(SpherePreviewViewModel model, IntSupplier insertionIndex) {
        this.model = model;
        setId("sphere-preview");
        getChildren().add(canvas);
        setMinSize(200, 200);
        setPrefSize(520, 520);
        for (Observable o : List.<Observable>of(model.projectionProperty(), model.boundaryProperty(),
                model.verticesProperty(), model.centerProperty(), model.limbAxisProperty(),
                model.validPointsProperty())) {
            o.addListener(x -> draw());
        }
        setOnMousePressed(e -> {
            pressX = lastX = e.getX();
            pressY = lastY = e.getY();
            dragged = false;
        });
        setOnMouseDragged(e -> {
            if (Math.hypot(e.getX() - pressX, e.getY() - pressY) > CLICK_SLOP) {
                dragged = true;
            }
            if (dragged) {
                model.drag(e.getX() - lastX, e.getY() - lastY, radius());
            }
            lastX = e.getX();
            lastY = e.getY();
        });
        setOnMouseReleased(e -> {
            if (!dragged && e.getButton() == MouseButton.PRIMARY) {
                model.addVertexAt(toUnitX(e.getX()), toUnitY(e.getY()), insertionIndex.getAsInt());
            }
        });
    }

    /** The sphere's radius in pixels. */
    double radius() {
        return Math.max(10, Math.min(getWidth(), getHeight()) / 2 - 24);
    }

    /** The unit-disc x of pixel column {@code px}. */
    double toUnitX(double px) {
        return (px - getWidth() / 2) / radius();
    }

    /** The unit-disc y of pixel row {@code py} (up is positive). */
    double toUnitY(double py) {
        return -(py - getHeight() / 2) / radius();
    }

    /** The pixel where direction {@code v} is drawn, with its depth. */
    double[] toPixel(Vec3 v) {
        SphereProjection.Point p = model.projectionProperty().get().project(v);
        return new double[] {getWidth() / 2 + p.x() * radius(), getHeight() / 2 - p.y() * radius(), p.depth()};
    }

    @Override
    protected void layoutChildren() {
        if (canvas.getWidth() != getWidth() || canvas.getHeight() != getHeight()) {
            canvas.setWidth(getWidth());
            canvas.setHeight(getHeight());
            draw();
        }
    }

    private void draw() {
        GraphicsContext g = canvas.getGraphicsContext2D();
        double w = getWidth(), h = getHeight(), r = radius(), cx = w / 2, cy = h / 2;
        g.clearRect(0, 0, w, h);
        if (w <= 0 || h <= 0) {
            return;
        }
        g.setFill(new RadialGradient(0, 0, cx - r * 0.3, cy - r * 0.35, r * 1.4, false, CycleMethod.NO_CYCLE,
                new Stop(0, Color.web("#ffffff")), new Stop(1, Color.web("#cfd8dc"))));
        g.fillOval(cx - r, cy - r, 2 * r, 2 * r);
        g.setStroke(Color.web("#78909c"));
        g.setLineWidth(1);
        g.strokeOval(cx - r, cy - r, 2 * r, 2 * r);
        drawGrid(g);
        g.setFill(VALID);
        for (Vec3 v : model.validPointsProperty().get()) {
            double[] p = toPixel(v);
            if (p[2] >= 0) {
                double d = 1.5 + 1.5 * p[2]; // smaller towards the rim, where the sphere is seen at a slant
                g.fillOval(p[0] - d / 2, p[1] - d / 2, d, d);
            }
        }
        for (List<Vec3> curve : model.boundaryProperty().get()) {
            polyline(g, curve, BOUNDARY, 2.5);
        }
        drawAxis(g, Vec3.X, "X", Color.web("#c62828"));
        drawAxis(g, Vec3.Y, "Y", Color.web("#2e7d32"));
        drawAxis(g, Vec3.Z, "Z", Color.web("#1565c0"));
        Vec3 limb = model.limbAxisProperty().get();
        if (limb != null) {
            double[] p = toPixel(limb);
            g.setStroke(fade(LIMB, p[2]));
            g.setLineWidth(2.5);
            g.setLineDashes(p[2] >= 0 ? null : new double[] {5, 4});
            g.strokeLine(cx, cy, p[0], p[1]);
            g.setLineDashes(null);
            g.setFill(fade(LIMB, p[2]));
            g.fillOval(p[0] - 5, p[1] - 5, 10, 10);
            label(g, "limb", p[0] + 8, p[1] - 6, fade(LIMB, p[2]));
        }
        Vec3 c = model.centerProperty().get();
        if (c != null) {
            double[] p = toPixel(c);
            g.setStroke(fade(CENTER, p[2]));
            g.setLineWidth(2.5);
            g.strokeLine(p[0] - 7, p[1] - 7, p[0] + 7, p[1] + 7);
            g.strokeLine(p[0] - 7, p[1] + 7, p[0] + 7, p[1] - 7);
            label(g, "centre", p[0] + 9, p[1] + 14, fade(CENTER, p[2]));
        }
        List<Vec3> vs = model.verticesProperty().get();
        for (int i = 0; i < vs.size(); i++) {
            double[] p = toPixel(vs.get(i));
            Color col = fade(VERTEX, p[2]);
            g.setFill(p[2] >= 0 ? col : Color.TRANSPARENT);
            g.setStroke(col);
            g.setLineWidth(1.5);
            g.fillOval(p[0] - 4, p[1] - 4, 8, 8);
            g.strokeOval(p[0] - 4, p[1] - 4, 8, 8);
            label(g, Integer.toString(i), p[0] + 6, p[1] - 5, col);
        }
    }

    /** Parallels and meridians every 30 degrees, near side only, for a sense of the turn. */
    private void drawGrid(GraphicsContext g) {
        Color faint = GRID.deriveColor(0, 1, 1, 0.45);
        for (int lat = -60; lat <= 60; lat += 30) {
            double y = Math.sin(Math.toRadians(lat));
            if (Math.abs(y) < 1) {
                nearOnly(g, BoundaryCurves.circle(Vec3.Y, 90 - lat), faint);
            }
        }
        for (int lon = 0; lon < 180; lon += 30) {
            double a = Math.toRadians(lon);
            nearOnly(g, BoundaryCurves.circle(new Vec3(Math.cos(a), 0, Math.sin(a)), 90), faint);
        }
    }

    private void nearOnly(GraphicsContext g, List<Vec3> curve, Color color) {
        g.setStroke(color);
        g.setLineWidth(0.8);
        double[] prev = null;
        for (Vec3 v : curve) {
            double[] p = toPixel(v);
            if (prev != null && p[2] >= 0 && prev[2] >= 0) {
                g.strokeLine(prev[0], prev[1], p[0], p[1]);
            }
            prev = p;
        }
    }

    /** A curve, each segment solid on the near side and dashed and faint on the far side. */
    private void polyline(GraphicsContext g, List<Vec3> curve, Color color, double width) {
        double[] prev = null;
        for (Vec3 v : curve) {
            double[] p = toPixel(v);
            if (prev != null) {
                boolean near = prev[2] + p[2] >= 0;
                g.setStroke(fade(color, near ? 1 : -1));
                g.setLineWidth(near ? width : width * 0.6);
                g.setLineDashes(near ? null : new double[] {4, 4});
                g.strokeLine(prev[0], prev[1], p[0], p[1]);
            }
            prev = p;
        }
        g.setLineDashes(null);
    }

    private void drawAxis(GraphicsContext g, Vec3 axis, String name, Color color) {
        SphereProjection.Point p = model.projectionProperty().get().project(axis);
        double r = radius() * 1.08; // just outside the sphere, where the axis leaves it
        label(g, name, getWidth() / 2 + p.x() * r - 4, getHeight() / 2 - p.y() * r + 4, fade(color, p.depth()));
    }

    private static void label(GraphicsContext g, String text, double x, double y, Color color) {
        g.setFont(Font.font(12));
        g.setFill(color);
        g.fillText(text, x, y);
    }

    /** The far side's colours are faint. */
    private static Color fade(Color c, double depth) {
        return depth >= 0 ? c : c.deriveColor(0, 0.5, 1.2, 0.45);
    }
}
