package org.evojoint.gui.run;

import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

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
        return (period, tick) -> {
            ScheduledFuture<?> f = DaemonTicker.EXECUTOR.scheduleWithFixedDelay(tick, period.toMillis(),
                    period.toMillis(), TimeUnit.MILLISECONDS);
            return () -> f.cancel(false);
        };
    }

    /** Holds the daemon ticker's thread, created when {@link #daemon()} first schedules something. */
    final class DaemonTicker {
        private static final ScheduledExecutorService EXECUTOR = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "evojoint-gui-ticker");
            t.setDaemon(true);
            return t;
        });

        private DaemonTicker() {
        }
    }
}
