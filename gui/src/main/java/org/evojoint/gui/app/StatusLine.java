package org.evojoint.gui.app;

import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;

/** The window's status bar as a model: the last message, one line, and whether it reports a failure. */
public final class StatusLine {

    private final ReadOnlyStringWrapper text = new ReadOnlyStringWrapper(this, "text", "");
    private final ReadOnlyBooleanWrapper error = new ReadOnlyBooleanWrapper(this, "error");

    /** Shows {@code message}; returns true, for the actions' results. */
    public boolean info(String message) {
        show(message, false);
        return true;
    }

    /** Shows a failure; returns false, for the actions' results. */
    public boolean fail(String message) {
        show(message, true);
        return false;
    }

    private void show(String message, boolean isError) {
        text.set(message == null ? "" : message.strip().replaceAll("\\s*\\R\\s*", " "));
        error.set(isError);
    }

    public ReadOnlyStringProperty textProperty() {
        return text.getReadOnlyProperty();
    }

    public ReadOnlyBooleanProperty errorProperty() {
        return error.getReadOnlyProperty();
    }
}
