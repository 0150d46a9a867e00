package org.evojoint.gui.setup.view;

import javafx.beans.binding.BooleanBinding;
import javafx.geometry.Insets;
import javafx.scene.control.TitledPane;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.VBox;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.config.ConstraintConfig;

/**
 * The constraint section: the shape, then the cone's centre and radius or the polygon's centre and vertex table.
 * Switching the shape keeps the other shape's keys, so switching back restores them.
 */
final class ConstraintEditor {

    private final VertexTable vertices;
    private final TitledPane pane;

    ConstraintEditor(SetupViewModel m) {
        FormRows shape = new FormRows(m);
        shape.choice("constraint.type", "Shape", m.shapeProperty(), ConstraintConfig.Shape.values());

        FormRows cone = new FormRows(m);
        cone.direction("constraint.cone.center", "Cone centre", m.coneCenterProperty());
        cone.number("constraint.cone.radiusDeg", "Radius (deg)", m.coneRadiusDegProperty());

        vertices = new VertexTable(m);
        FormRows polygon = new FormRows(m);
        polygon.direction("constraint.polygon.center", "Polygon centre", m.polygonCenterProperty());
        polygon.custom("constraint.polygon.vertices", "Vertices", vertices.node(), vertices.table());

        BooleanBinding isCone = m.shapeProperty().isEqualTo(ConstraintConfig.Shape.CONE);
        show(cone.grid(), isCone);
        show(polygon.grid(), isCone.not());
        cone.grid().setId("cone-keys");
        polygon.grid().setId("polygon-keys");
        VBox content = new VBox(0, shape.grid(), cone.grid(), polygon.grid());
        content.setPadding(Insets.EMPTY); // as the other sections' grids: their own padding only
        pane = new TitledPane("Constraint", content);
        pane.setId("section-constraint");
    }

    TitledPane pane() {
        return pane;
    }

    VertexTable vertices() {
        return vertices;
    }

    private static void show(GridPane g, BooleanBinding when) {
        g.visibleProperty().bind(when);
        g.managedProperty().bind(when);
    }
}
