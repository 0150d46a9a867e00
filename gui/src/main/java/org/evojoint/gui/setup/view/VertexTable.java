package org.evojoint.gui.setup.view;

import javafx.beans.Observable;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.geometry.Pos;
import javafx.scene.control.Button;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;
import javafx.scene.control.cell.TextFieldTableCell;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;
import javafx.util.converter.DefaultStringConverter;

import org.evojoint.gui.setup.SetupViewModel;
import org.evojoint.gui.setup.TextValues;
import org.evojoint.quaternion.Vec3;

/**
 * The polygon's vertices as a table (index, x, y, z; the components editable), with buttons that add a vertex
 * after the selected one, remove it and move it up or down. An edited cell is committed through the model, so
 * a text that is not a number gets the CLI's message under {@code constraint.vertices[i]}.
 */
final class VertexTable {

    /** One row: the vertex at {@code index}. */
    record Row(int index, Vec3 vertex) {
    }

    private final SetupViewModel model;
    private final TableView<Row> table = new TableView<>();
    private final ObservableList<Row> rows = FXCollections.observableArrayList();
    private final VBox node;

    VertexTable(SetupViewModel model) {
        this.model = model;
        table.setId("vertex-table");
        table.setEditable(true);
        table.setItems(rows);
        table.setPrefHeight(220);
        table.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        TableColumn<Row, Number> index = new TableColumn<>("#");
        index.setCellValueFactory(c -> new ReadOnlyObjectWrapper<>(c.getValue().index()));
        index.setEditable(false);
        index.setSortable(false);
        index.setPrefWidth(40);
        index.setMaxWidth(50);
        table.getColumns().add(index);
        for (int axis = 0; axis < 3; axis++) {
            table.getColumns().add(component(axis));
        }
        model.vertices().addListener((Observable o) -> refresh());
        refresh();

        Button add = button("vertex-add", "Add", this::add);
        Button remove = button("vertex-remove", "Remove", () -> model.removeVertex(selected()));
        Button up = button("vertex-up", "Up", () -> move(-1));
        Button down = button("vertex-down", "Down", () -> move(1));
        remove.disableProperty().bind(table.getSelectionModel().selectedIndexProperty().lessThan(0));
        up.disableProperty().bind(table.getSelectionModel().selectedIndexProperty().lessThan(1));
        down.disableProperty().bind(table.getSelectionModel().selectedIndexProperty().lessThan(0)
                .or(table.getSelectionModel().selectedIndexProperty().greaterThanOrEqualTo(
                        javafx.beans.binding.Bindings.size(rows).subtract(1))));
        HBox buttons = new HBox(6, add, remove, up, down);
        buttons.setAlignment(Pos.CENTER_LEFT);
        node = new VBox(6, table, buttons);
    }

    VBox node() {
        return node;
    }

    TableView<Row> table() {
        return table;
    }

    /** Where a new vertex goes: after the selected one, or at the end. */
    int insertionIndex() {
        int i = selected();
        return i < 0 ? model.vertices().size() : i + 1;
    }

    private TableColumn<Row, String> component(int axis) {
        TableColumn<Row, String> c = new TableColumn<>(String.valueOf("xyz".charAt(axis)));
        c.setCellValueFactory(r -> new ReadOnlyObjectWrapper<>(TextValues.formatShort(r.getValue().vertex().toArray()[axis])));
        c.setCellFactory(TextFieldTableCell.forTableColumn(new DefaultStringConverter()));
        c.setSortable(false);
        c.setOnEditCommit(e -> {
            if (e.getNewValue().equals(e.getOldValue())) {
                return; // the cell shows six digits: taking them unchanged would round the vertex
            }
            if (!model.commitVertexComponent(e.getRowValue().index(), axis, e.getNewValue())) {
                table.refresh(); // the cell shows the vertex again; the message is under the table
            }
        });
        return c;
    }

    private void refresh() {
        int keep = selected();
        ObservableList<Row> fresh = FXCollections.observableArrayList();
        for (int i = 0; i < model.vertices().size(); i++) {
            fresh.add(new Row(i, model.vertices().get(i)));
        }
        rows.setAll(fresh);
        if (keep >= 0 && keep < rows.size()) {
            table.getSelectionModel().select(keep);
        }
    }

    private void add() {
        int at = insertionIndex();
        model.insertMidpointVertex(at);
        table.getSelectionModel().select(at);
    }

    private void move(int by) {
        int i = selected();
        boolean moved = by < 0 ? model.moveVertexUp(i) : model.moveVertexDown(i);
        if (moved) {
            table.getSelectionModel().select(i + by);
        }
    }

    private int selected() {
        return table.getSelectionModel().getSelectedIndex();
    }

    private static Button button(String id, String text, Runnable action) {
        Button b = new Button(text);
        b.setId(id);
        b.setOnAction(e -> action.run());
        return b;
    }
}
