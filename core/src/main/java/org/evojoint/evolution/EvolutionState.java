package org.evojoint.evolution;

import java.util.List;

/**
 * Everything a run needs to continue after generation {@link #generation()}: the evaluated population, the
 * state of the GA's random generator, the best individual so far and the statistics history. A checkpoint is
 * this state written to disk; resuming from it gives exactly the results of an uninterrupted run. Immutable:
 * the lists are copied, individuals are immutable, the generator state is copied in and out.
 *
 * @param generation     the last evaluated generation (0 is the initial population)
 * @param population     the evaluated individuals of that generation, in order
 * @param rngState       the GA generator's state after producing and evaluating that generation
 * @param best           the fittest individual of the run so far (earliest wins ties)
 * @param bestGeneration the generation {@code best} was evaluated in
 * @param history        statistics of generations 0 .. {@code generation}
 * @param elapsedSeconds wall time of the run so far
 */
public record EvolutionState(int generation, List<Individual> population, long[] rngState, Individual best,
                             int bestGeneration, List<GenerationStats> history, double elapsedSeconds) {

    public EvolutionState {
        population = List.copyOf(population);
        history = List.copyOf(history);
        rngState = rngState.clone();
    }

    /** A copy of the generator's state words. */
    @Override
    public long[] rngState() {
        return rngState.clone();
    }

    /** The last evaluated generation's members, in population order. */
    public Generation lastGeneration() {
        return Generation.of(history.get(history.size() - 1), population);
    }
}
