package org.evojoint.gui.run;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * The training curve between the engine's threads and the UI thread: epochs are added from any worker and taken
 * in batches on the UI thread, with at most one batch asked for at a time, so that fast trainings do not flood
 * the UI thread. The curve follows the individual whose training started last (its epoch 0); the epochs of the
 * others, trained at the same time by other workers, are dropped.
 */
final class CurveBuffer {

    /** The epochs since the last batch, and whether they start a new curve (replacing the one shown). */
    record Batch(List<EpochPoint> points, boolean fresh) {
    }

    private final Object lock = new Object();
    private final List<EpochPoint> pending = new ArrayList<>(); // guarded by lock
    private boolean restart;                                    // guarded by lock
    private int followedGeneration = -1;                        // guarded by lock
    private int followedIndex = -1;                             // guarded by lock
    private final AtomicBoolean batchAsked = new AtomicBoolean();

    /**
     * Adds the SSE before update {@code epoch} of individual {@code index} of generation {@code g}; any thread.
     *
     * @return true when the caller must have {@link #take()} called (on the UI thread): no batch is asked for yet
     */
    boolean add(int g, int index, int epoch, double sse) {
        synchronized (lock) {
            if (epoch == 0) {
                followedGeneration = g;
                followedIndex = index;
                pending.clear();
                restart = true;
            }
            if (g != followedGeneration || index != followedIndex) {
                return false;
            }
            pending.add(new EpochPoint(epoch, sse));
        }
        return !batchAsked.getAndSet(true);
    }

    /** The epochs added since the last batch; the next {@link #add} asks for a batch again. */
    Batch take() {
        batchAsked.set(false);
        synchronized (lock) {
            Batch b = new Batch(List.copyOf(pending), restart);
            pending.clear();
            restart = false;
            return b;
        }
    }
}
