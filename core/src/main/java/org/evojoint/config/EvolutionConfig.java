package org.evojoint.config;

import java.util.List;

import org.evojoint.network.Activation;

/**
 * The {@code evolution} section: the genome, the genetic algorithm and the fitness. Defaults are Table I of the
 * paper where it gives a value. Documented key by key in {@code docs/evolution.md}.
 *
 * @param generations          generations evaluated, the initial one included
 * @param population           individuals per generation
 * @param maxHidden            hidden nodes the genome can express
 * @param connectivity         which links the genome can express: {@code gmlp} (every forward link) or
 *                             {@code layered} (links between adjacent layers only)
 * @param hiddenLayers         layers the hidden nodes are divided into, in node order; 0 means no division: for
 *                             {@code gmlp} every hidden node may feed every later one (a network as deep as it
 *                             has hidden nodes), for {@code layered} one hidden layer. With {@code k > 0}, a
 *                             {@code gmlp} link may go from any layer to any later one (skip links included)
 *                             but not within a layer, which bounds a network's depth, and so its query latency,
 *                             by {@code k} hidden activations
 * @param evolveLinks          whether structure bits evolve (off: every possible link present)
 * @param evolveHidden         whether hidden-node markers evolve (off: every hidden node expressed)
 * @param evolveEpochs         whether the number of training epochs evolves (off: {@code training.maxEpochs})
 * @param evolveInitialStep    whether RPROP's initial step evolves (off: {@code training.initialStep})
 * @param evolveActivations    whether each node's activation function evolves among {@code activations}
 * @param evolveTemplates      whether the templates' gain parameters evolve (off: gain 1)
 * @param activations          the templates a node may use when activations evolve
 * @param hiddenActivation     the hidden nodes' function when activations do not evolve
 * @param outputActivation     the output nodes' function when activations do not evolve
 * @param regularizationWeight {@code a2} of {@code F = a1/(1 + SSE_validation) + a2/(1 + links)}, {@code a1 = 1 - a2}
 * @param tournamentSize       individuals per tournament
 * @param winProbability       probability that the fittest of a tournament wins (otherwise a random other one)
 * @param crossoverRate        probability that a pair of parents is recombined (two-point)
 * @param mutationRate         per-bit flip probability; NaN means {@code 1 / genome length}
 * @param elitism              best individuals copied unchanged into the next generation
 * @param lamarckian           whether offspring start from their first parent's trained weights
 * @param initialDensity       probability that a structure bit (and a hidden marker) is set in the initial
 *                             population; 1 gives fully connected networks that evolution prunes
 * @param minEpochs            the smallest number of epochs the epoch gene encodes
 * @param epochBits            bits of the epoch gene
 * @param seed                 the evolution's random seed (the dataset has its own)
 */
public record EvolutionConfig(int generations, int population, int maxHidden, String connectivity, int hiddenLayers,
                              boolean evolveLinks, boolean evolveHidden, boolean evolveEpochs,
                              boolean evolveInitialStep, boolean evolveActivations, boolean evolveTemplates,
                              List<Activation> activations, Activation hiddenActivation, Activation outputActivation,
                              double regularizationWeight, int tournamentSize, double winProbability,
                              double crossoverRate, double mutationRate, int elitism, boolean lamarckian,
                              double initialDensity, int minEpochs, int epochBits, long seed) {

    public static final List<String> CONNECTIVITIES = List.of("gmlp", "layered");

    /** Table I's settings. */
    public static final EvolutionConfig DEFAULT = new EvolutionConfig(50, 20, 20, "gmlp", 0, true, true, true, false,
            false, false, List.of(Activation.LOGISTIC, Activation.TANH, Activation.IDENTITY), Activation.LOGISTIC,
            Activation.IDENTITY, 0.01, 2, 1.0, 0.8, Double.NaN, 0, false, 1.0, 1, 9, 1);

    public EvolutionConfig {
        activations = List.copyOf(activations);
        if (hiddenLayers < 0 || hiddenLayers > Math.max(1, maxHidden)) {
            throw new IllegalArgumentException("hiddenLayers must be in [0, max(1, maxHidden)], got " + hiddenLayers);
        }
    }

    /** The hidden layers of the genome: {@code hiddenLayers}, or its meaning when 0. */
    public int effectiveHiddenLayers() {
        if (hiddenLayers > 0) {
            return hiddenLayers;
        }
        return layered() ? 1 : Math.max(1, maxHidden);
    }

    public boolean layered() {
        return connectivity.equals("layered");
    }

    public EvolutionConfig withSeed(long s) {
        return new EvolutionConfig(generations, population, maxHidden, connectivity, hiddenLayers, evolveLinks,
                evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations,
                hiddenActivation, outputActivation, regularizationWeight, tournamentSize, winProbability,
                crossoverRate, mutationRate, elitism, lamarckian, initialDensity, minEpochs, epochBits, s);
    }

    public EvolutionConfig withGenerations(int g) {
        return new EvolutionConfig(g, population, maxHidden, connectivity, hiddenLayers, evolveLinks, evolveHidden,
                evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations, hiddenActivation,
                outputActivation, regularizationWeight, tournamentSize, winProbability, crossoverRate, mutationRate,
                elitism, lamarckian, initialDensity, minEpochs, epochBits, seed);
    }
}
