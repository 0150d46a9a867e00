package org.evojoint.evolution;

/**
 * Observes a run. The CLI's progress display and the GUI consume the same calls. Calls come from the thread that
 * runs the engine, except {@link #trainingEpoch} and {@link #individualEvaluated}, which come from the worker
 * threads, several at a time: an implementation must be thread-safe and quick (it runs inside training).
 */
public interface EvolutionListener {

    /** A generation's evaluation starts. */
    default void generationStarted(int generation, int generations) {
    }

    /**
     * One epoch of the training of individual {@code index} of {@code generation}: {@code sse} is its training
     * SSE before update {@code epoch} (epoch 0 is the initial network; the values are those of
     * {@code TrainingResult.trajectory}). Called from a worker thread, once per epoch: keep it cheap. Elites and
     * other individuals that are not trained again report no epochs.
     */
    default void trainingEpoch(int generation, int index, int epoch, double sse) {
    }

    /** One individual of the current generation finished training ({@code done} of {@code total}); worker thread. */
    default void individualEvaluated(int generation, int done, int total) {
    }

    /**
     * A generation is evaluated: its statistics and members, and {@code state}, the run's state after it
     * (checkpoint material). A generation abandoned by a stop is never reported.
     */
    default void generationCompleted(Generation generation, EvolutionState state) {
    }

    /** The run paused after completing {@code generation} (the engine waits for resume or stop). */
    default void paused(int generation) {
    }

    /** The paused run continues after {@code generation}. */
    default void resumed(int generation) {
    }

    /**
     * The run was stopped; {@code lastCompleted} is the last generation it completed (and checkpointed), -1 when
     * it completed none.
     */
    default void stopped(int lastCompleted) {
    }

    EvolutionListener NONE = new EvolutionListener() {
    };
}
