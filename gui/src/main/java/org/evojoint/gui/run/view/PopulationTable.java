package org.evojoint.gui.run.view;

import java.util.Comparator;
import java.util.function.DoubleFunction;
import java.util.function.ToDoubleFunction;

import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.collections.ListChangeListener;
import javafx.collections.transformation.SortedList;
import javafx.geometry.Pos;
import javafx.scene.control.Label;
import javafx.scene.control.TableCell;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;

import org.evojoint.gui.run.MemberRow;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.workspace.Workspace;

/**
 * The current generation's population, one {@link MemberRow} per member, sortable by every column. Selecting a row
 * shows its member in the workspace ({@link Workspace#memberProperty()}, {@link Workspace#netProperty()}). While
 * {@link #followFittestProperty()} is on (the default, and again after a new run is shown), the fittest is
 * selected after each generation; picking another row turns it off, so the user's pick stays shown.
 */
final class PopulationTable {

    private final Workspace workspace;
    private final RunViewModel vm;
    private final TableView<MemberRow> table = new TableView<>();
    private final SortedList<MemberRow> sorted;
    private final BooleanProperty followFittest = new SimpleBooleanProperty(this, "followFittest", true);
    private boolean selecting; // the selection is being made here, not by the user

    PopulationTable(Workspace workspace) {
        this.workspace = workspace;
        this.vm = workspace.run();
        sorted = new SortedList<>(vm.getMembers());
        sorted.comparatorProperty().bind(table.comparatorProperty());
        table.setItems(sorted);
        table.setId("population");
        table.setPlaceholder(new Label("no generation completed yet"));
        table.setColumnResizePolicy(TableView.CONSTRAINED_RESIZE_POLICY_FLEX_LAST_COLUMN);
        table.getColumns().add(column("rank", MemberRow::rank, d -> Integer.toString((int) d)));
        table.getColumns().add(column("fitness", MemberRow::fitness, NumberText::significant));
        table.getColumns().add(column("validation SSE", MemberRow::validationSse, NumberText::significant));
        table.getColumns().add(column("validation MSE", MemberRow::validationMse, NumberText::scientific));
        table.getColumns().add(column("hidden", MemberRow::hidden, d -> Integer.toString((int) d)));
        table.getColumns().add(column("links", MemberRow::links, d -> Integer.toString((int) d)));
        table.getColumns().add(column("epochs", MemberRow::epochs, d -> Integer.toString((int) d)));
        table.getSelectionModel().selectedItemProperty().addListener((o, was, row) -> selected(row));
        vm.getMembers().addListener((ListChangeListener<MemberRow>) c -> membersChanged());
        followFittest.addListener((o, was, on) -> {
            if (on) {
                selectFittest();
            }
        });
        membersChanged();
    }

    TableView<MemberRow> table() {
        return table;
    }

    /** Whether the fittest is selected after each generation. */
    BooleanProperty followFittestProperty() {
        return followFittest;
    }

    private static TableColumn<MemberRow, Number> column(String title, ToDoubleFunction<MemberRow> value,
                                                         DoubleFunction<String> text) {
        TableColumn<MemberRow, Number> c = new TableColumn<>(title);
        c.setId(title.replace(' ', '-'));
        c.setCellValueFactory(f -> new ReadOnlyObjectWrapper<>(value.applyAsDouble(f.getValue())));
        c.setComparator(Comparator.comparingDouble(Number::doubleValue));
        c.setCellFactory(col -> new TableCell<>() {
            @Override
            protected void updateItem(Number n, boolean empty) {
                super.updateItem(n, empty);
                setText(empty || n == null ? null : text.apply(n.doubleValue()));
                setAlignment(Pos.CENTER_RIGHT);
            }
        });
        return c;
    }

    private void membersChanged() {
        if (vm.getMembers().isEmpty()) {
            followFittest.set(true); // a new run is shown: its fittest first
        } else if (followFittest.get()) {
            selectFittest();
        }
    }

    private void selectFittest() {
        for (MemberRow r : sorted) {
            if (r.rank() == 1) {
                selecting = true;
                try {
                    table.getSelectionModel().select(r);
                } finally {
                    selecting = false;
                }
                show(r);
                return;
            }
        }
    }

    /** The user's pick (a row replaced by a new generation leaves no selection, and changes nothing shown). */
    private void selected(MemberRow row) {
        if (row == null || selecting) {
            return;
        }
        followFittest.set(row.rank() == 1);
        show(row);
    }

    private void show(MemberRow row) {
        vm.shownMember(row).ifPresent(workspace.memberProperty()::set);
        vm.shownNet(row).ifPresent(workspace.netProperty()::set);
    }
}
