package org.evojoint.sweep;

import org.evojoint.evolution.EvolutionListener;

/**
 * Hears a sweep's progress: which cell starts and how it ends, and, as an {@link EvolutionListener}, the
 * generations of the cell being run. Called from the sweep's thread (the evolution calls as the engine makes
 * them).
 */
public interface SweepListener extends EvolutionListener {

    /**
     * The shard's cells: {@code total} of them, {@code done} already complete before this session.
     *
     * @param generations the generations of all the shard's cells, and {@code doneGenerations} of them already
     *                    checkpointed
     */
    default void started(int total, int done, long generations, long doneGenerations) {
    }

    /** Cell {@code cell} begins (or continues from its checkpoint, at {@code fromGeneration}). */
    default void cellStarted(SweepCell cell, int fromGeneration) {
    }

    /** Cell {@code cell} is complete. */
    default void cellCompleted(SweepCell cell) {
    }

    SweepListener NONE = new SweepListener() {
    };
}
