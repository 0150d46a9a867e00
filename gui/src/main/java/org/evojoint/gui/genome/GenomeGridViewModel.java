package org.evojoint.gui.genome;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;

import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.shown.ShownMember;

/**
 * The genome grid's model: the {@link GenomeGrid} of the selected member (null when none is), a title, and the
 * one-line description of the cell under the pointer. Follows the member property it is given (the workspace's).
 */
public final class GenomeGridViewModel {

    static final String NO_MEMBER = "No individual selected: select one in the run's population table.";

    private final ReadOnlyObjectWrapper<GenomeGrid> grid = new ReadOnlyObjectWrapper<>(this, "grid");
    private final ReadOnlyStringWrapper title = new ReadOnlyStringWrapper(this, "title", NO_MEMBER);
    private final ReadOnlyStringWrapper status = new ReadOnlyStringWrapper(this, "status", "");

    /** A model that shows the member {@code member} holds, now and whenever it changes. */
    public GenomeGridViewModel(ObjectProperty<ShownMember> member) {
        member.addListener((o, was, now) -> show(now));
        show(member.get());
    }

    private void show(ShownMember m) {
        status.set("");
        if (m == null) {
            grid.set(null);
            title.set(NO_MEMBER);
            return;
        }
        GenomeGrid g;
        try {
            g = GenomeGrid.of(m.layout(), m.member().genome());
        } catch (IllegalArgumentException e) {
            // a genome that is not of this layout (it has another length): said in the title, not thrown at the view
            grid.set(null);
            title.set("Genome of " + m.label() + " not shown: " + ErrorMessages.of(e));
            return;
        }
        grid.set(g);
        title.set("Genome of " + m.label() + ": " + g.summary());
    }

    /** The grid shown; null when no member is selected. */
    public ReadOnlyObjectProperty<GenomeGrid> gridProperty() {
        return grid.getReadOnlyProperty();
    }

    public ReadOnlyStringProperty titleProperty() {
        return title.getReadOnlyProperty();
    }

    /** What the hovered cell holds, or empty. */
    public ReadOnlyStringProperty statusProperty() {
        return status.getReadOnlyProperty();
    }

    /** The pointer is over cell {@code row}, {@code column}; outside the grid it clears the status. */
    public void hover(int row, int column) {
        GenomeGrid g = grid.get();
        if (g == null || row < 0 || column < 0 || row >= g.size() || column >= g.size()) {
            status.set("");
        } else {
            status.set(g.describe(row, column));
        }
    }

    /** The pointer left the grid. */
    public void clearHover() {
        status.set("");
    }
}
