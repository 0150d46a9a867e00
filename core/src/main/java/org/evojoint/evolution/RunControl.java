package org.evojoint.evolution;

/**
 * Pauses, resumes and stops a running evolution from another thread (a GUI's button, a sweep's deadline).
 * Thread-safe. One control serves one run: once stopped it stays stopped, so continuing a stopped run takes a
 * new control.
 *
 * <ul>
 *   <li>{@link #pause()} takes effect after the current generation: the engine completes and checkpoints it,
 *       then waits until {@link #resume()} or {@link #stop()};</li>
 *   <li>{@link #stop()} takes effect at once: every running training sees it at its next epoch and abandons, the
 *       generation in progress is discarded, and the run returns what it had after its last completed
 *       generation, whose checkpoint stays valid for resuming.</li>
 * </ul>
 * Neither changes any result: a run paused and resumed, or stopped and resumed from its checkpoint, ends exactly
 * as an uninterrupted one.
 */
public final class RunControl {

    private volatile boolean stopRequested;
    private boolean pauseRequested; // guarded by this

    /** Asks the run to pause after its current generation. */
    public synchronized void pause() {
        if (!stopRequested) {
            pauseRequested = true;
        }
    }

    /** Lifts a pause (requested or in effect). */
    public synchronized void resume() {
        pauseRequested = false;
        notifyAll();
    }

    /** Stops the run at once; lifts a pause. */
    public synchronized void stop() {
        stopRequested = true;
        pauseRequested = false;
        notifyAll();
    }

    /** Whether {@link #stop()} was called: one volatile read, cheap enough for every epoch. */
    public boolean isStopRequested() {
        return stopRequested;
    }

    public synchronized boolean isPauseRequested() {
        return pauseRequested;
    }

    /**
     * Called by the engine between generations: while a pause is requested, tells {@code listener} and waits for
     * resume or stop. Returns whether the run is to stop.
     */
    boolean awaitBetweenGenerations(int completed, EvolutionListener listener) throws InterruptedException {
        boolean waited = false;
        synchronized (this) {
            if (pauseRequested && !stopRequested) {
                waited = true;
            }
        }
        if (waited) {
            listener.paused(completed); // outside the monitor: a listener may call resume() or stop()
            synchronized (this) {
                while (pauseRequested && !stopRequested) {
                    wait();
                }
            }
            if (!stopRequested) {
                listener.resumed(completed);
            }
        }
        return stopRequested;
    }
}
