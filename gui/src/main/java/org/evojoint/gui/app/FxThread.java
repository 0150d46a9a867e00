package org.evojoint.gui.app;

import javafx.application.Platform;

import org.evojoint.gui.common.UiThread;

/** The application's {@link UiThread}: tasks run on the JavaFX application thread, at once when already there. */
public final class FxThread {

    private FxThread() {
    }

    /** {@code Platform.runLater}, or the task itself when called on the JavaFX application thread. */
    public static UiThread get() {
        return task -> {
            if (Platform.isFxApplicationThread()) {
                task.run();
            } else {
                Platform.runLater(task);
            }
        };
    }
}
