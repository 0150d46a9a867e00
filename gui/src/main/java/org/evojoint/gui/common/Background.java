package org.evojoint.gui.common;

import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Where long work (an evolution, a dataset, a file) runs, so that the window never waits for it: in the
 * application {@link #daemonPool()}, in tests {@link #inline()} (the work runs to its end inside the call that
 * submits it, which makes a ViewModel test a plain sequential program).
 */
@FunctionalInterface
public interface Background extends Executor {

    /**
     * Daemon threads, created as needed and reused: they never keep the JVM alive after the window closes (an
     * evolution left running is abandoned; its last checkpoint stays resumable).
     */
    static Background daemonPool() {
        AtomicInteger count = new AtomicInteger();
        ExecutorService pool = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "evojoint-gui-background-" + count.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
        return pool::execute;
    }

    /** Runs every task at once on the calling thread (tests). */
    static Background inline() {
        return Runnable::run;
    }
}
