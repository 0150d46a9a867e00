package org.evojoint.experiment;

import java.util.EnumMap;
import java.util.Map;

import org.evojoint.dataset.Split;
import org.evojoint.genome.BitGenome;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.network.Network;

/**
 * What an evolution run gives: its fittest network and how it was found. Immutable.
 *
 * @param name           the configuration's name
 * @param completed      true when every configured generation was evaluated; false when the run was stopped
 *                       (the values are then those of the best network of the generations completed so far)
 * @param generations    generations evaluated, the initial one included
 * @param population     individuals per generation
 * @param evolutionSeed  {@code evolution.seed}
 * @param datasetSeed    {@code dataset.seed}
 * @param bestGeneration the generation the best network was evaluated in
 * @param fitness        its fitness
 * @param genome         its genome
 * @param network        its network with gains folded in, as {@code best-net.json} holds it
 * @param hidden         its hidden nodes
 * @param links          its links
 * @param epochs         the epochs it was trained
 * @param epochBudget    the epochs its genome allowed
 * @param initialStep    the RPROP initial step it was trained with
 * @param metrics        its metrics on the train and validation splits, and on the test split when not empty
 * @param wallSeconds    wall time of the run, across resumed sessions
 * @param threads        worker threads of the session that produced this result
 * @param mutationRate   the per-bit mutation rate used
 * @param genomeBits     the genome length
 */
public record EvolutionResult(String name, boolean completed, int generations, int population, long evolutionSeed,
                              long datasetSeed, int bestGeneration, double fitness, BitGenome genome, Network network,
                              int hidden, int links, int epochs, int epochBudget, double initialStep,
                              Map<Split, ErrorReport> metrics, double wallSeconds, int threads, double mutationRate,
                              int genomeBits) {

    public EvolutionResult {
        if (genome == null || network == null || metrics == null) {
            throw new IllegalArgumentException("an evolution result needs its genome, network and metrics");
        }
        if (generations < 1 || bestGeneration < 0 || bestGeneration >= generations) {
            throw new IllegalArgumentException("the best generation " + bestGeneration + " is not one of the "
                    + generations + " evaluated");
        }
        EnumMap<Split, ErrorReport> m = new EnumMap<>(Split.class);
        m.putAll(metrics);
        metrics = java.util.Collections.unmodifiableMap(m);
    }
}
