package org.evojoint.gui.app;

/** The answer to "the configuration has unsaved changes": save it first, throw the changes away, or go back. */
public enum UnsavedChoice {
    SAVE, DISCARD, CANCEL
}
