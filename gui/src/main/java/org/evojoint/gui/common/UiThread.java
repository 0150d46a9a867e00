package org.evojoint.gui.common;

import java.util.concurrent.Executor;

/**
 * Where results of background work reach the ViewModels: the one adapter between worker threads and the UI
 * thread. In the application it is {@code Platform::runLater} (javafx-graphics, added with the views); in tests
 * it is {@link #sameThread()}, so that a ViewModel can be driven and inspected without starting the toolkit.
 * ViewModels change their properties and lists only in tasks given to their {@code UiThread}.
 */
@FunctionalInterface
public interface UiThread extends Executor {

    /** Runs every task at once on the calling thread: for tests, and for code that is already on the UI thread. */
    static UiThread sameThread() {
        return Runnable::run;
    }
}
