package org.evojoint.gui.run;

import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/** {@link Ticker#daemon()}: one shared daemon thread, created on first use, which never keeps the JVM alive. */
final class DaemonTicker implements Ticker {

    static final DaemonTicker INSTANCE = new DaemonTicker();

    private DaemonTicker() {
    }

    /** Created when the first ticker schedules something (class initialisation is lazy and thread-safe). */
    private static final class Holder {
        static final ScheduledExecutorService EXECUTOR = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "evojoint-gui-ticker");
            t.setDaemon(true);
            return t;
        });
    }

    @Override
    public Runnable every(Duration period, Runnable tick) {
        long ms = Math.max(1, period.toMillis());
        ScheduledFuture<?> f = Holder.EXECUTOR.scheduleWithFixedDelay(tick, ms, ms, TimeUnit.MILLISECONDS);
        return () -> f.cancel(false);
    }
}
