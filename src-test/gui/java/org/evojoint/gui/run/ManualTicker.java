package org.evojoint.gui.run;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

/** A ticker a test ticks by hand: {@link #tick()} runs every task scheduled and not cancelled, once. */
final class ManualTicker implements Ticker {

    private final List<Runnable> tasks = new ArrayList<>();
    private final List<Duration> periods = new ArrayList<>();

    @Override
    public synchronized Runnable every(Duration period, Runnable tick) {
        tasks.add(tick);
        periods.add(period);
        return () -> {
            synchronized (this) {
                tasks.remove(tick);
            }
        };
    }

    void tick() {
        List<Runnable> now;
        synchronized (this) {
            now = List.copyOf(tasks);
        }
        now.forEach(Runnable::run);
    }

    synchronized int scheduled() {
        return tasks.size();
    }

    synchronized List<Duration> periods() {
        return List.copyOf(periods);
    }
}
