package org.evojoint.gui.run;

import java.time.Duration;

/**
 * What makes a followed run directory be read again: a task repeated at a fixed period until cancelled. The
 * application uses {@link #daemon()}; tests use a ticker they tick by hand, so that following a run is a plain
 * sequential program there.
 */
@FunctionalInterface
public interface Ticker {

    /**
     * Runs {@code tick} every {@code period}, on a thread of the ticker's choosing, until the returned action is
     * run. The tick must be quick (it should only post work elsewhere).
     */
    Runnable every(Duration period, Runnable tick);

    /** One shared daemon thread (created on first use), which never keeps the JVM alive. */
    static Ticker daemon() {
        return DaemonTicker.INSTANCE;
    }
}
