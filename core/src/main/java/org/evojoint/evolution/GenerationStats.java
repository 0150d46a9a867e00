package org.evojoint.evolution;

/**
 * Statistics of one evaluated generation, delivered to {@link EvolutionListener}s and written to
 * {@code generations.csv}. "Best" is the fittest individual of the generation.
 *
 * @param generation     0 for the initial population
 * @param bestFitness    fitness of the fittest
 * @param meanFitness    mean fitness
 * @param bestSse        the fittest's validation SSE
 * @param bestMse        the fittest's validation MSE
 * @param bestHidden     the fittest's hidden nodes
 * @param bestLinks      the fittest's links
 * @param bestEpochs     the fittest's training epochs
 * @param meanHidden     mean hidden nodes
 * @param meanLinks      mean links
 * @param meanEpochs     mean training epochs
 * @param bestEverFitness the best fitness seen so far in the run
 * @param seconds        wall time of this generation
 * @param elapsedSeconds wall time of the run so far (across resumed sessions)
 */
public record GenerationStats(int generation, double bestFitness, double meanFitness, double bestSse, double bestMse,
                              int bestHidden, int bestLinks, int bestEpochs, double meanHidden, double meanLinks,
                              double meanEpochs, double bestEverFitness, double seconds, double elapsedSeconds) {
}
