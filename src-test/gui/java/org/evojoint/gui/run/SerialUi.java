package org.evojoint.gui.run;

import org.evojoint.gui.common.UiThread;

/**
 * A same-thread UI for runs with several worker threads: their posts run on whichever thread makes them, but one
 * at a time, as on the real UI thread (a plain same-thread UI would let two workers change one property at once).
 */
final class SerialUi implements UiThread {

    @Override
    public synchronized void execute(Runnable task) {
        task.run();
    }
}
