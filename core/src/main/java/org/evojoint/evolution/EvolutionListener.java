package org.evojoint.evolution;

/**
 * Observes a run. The CLI's progress bar and the GUI consume the same calls. Calls come from the thread that
 * runs the engine, except {@link #individualEvaluated}, which may come from worker threads.
 */
public interface EvolutionListener {

    /** A generation's evaluation starts. */
    default void generationStarted(int generation, int generations) {
    }

    /** One individual of the current generation finished training ({@code done} of {@code total}). */
    default void individualEvaluated(int generation, int done, int total) {
    }

    /** A generation is evaluated; {@code state} is the run's state after it (checkpoint material). */
    default void generationCompleted(GenerationStats stats, EvolutionState state) {
    }

    EvolutionListener NONE = new EvolutionListener() {
    };
}
