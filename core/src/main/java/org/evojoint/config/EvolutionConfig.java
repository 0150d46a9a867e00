package org.evojoint.config;

import static org.evojoint.io.Checks.allPresent;
import static org.evojoint.io.Checks.intIn;
import static org.evojoint.io.Checks.numberIn;
import static org.evojoint.io.Checks.present;
import static org.evojoint.io.Checks.require;

import java.util.List;
import java.util.OptionalDouble;

import org.evojoint.network.Activation;

/**
 * The {@code evolution} section: the genome, the genetic algorithm and the fitness. Defaults are Table I of the
 * paper where it gives a value. Documented key by key in {@code docs/evolution.md}. Immutable; the values validate
 * themselves (messages name the {@code evolution} key, ranges as documented), and {@link #toBuilder()} changes
 * single keys.
 *
 * @param generations          generations evaluated, the initial one included, in [1, 10^6]
 * @param population           individuals per generation, in [2, 10^5]
 * @param maxHidden            hidden nodes the genome can express, in [0, 1000]
 * @param connectivity         which links the genome can express: {@code gmlp} (every forward link) or
 *                             {@code layered} (links between adjacent layers only)
 * @param hiddenLayers         layers the hidden nodes are divided into, in node order, in
 *                             {@code [0, max(1, maxHidden)]}; 0 means no division: for {@code gmlp} every hidden
 *                             node may feed every later one (a network as deep as it has hidden nodes), for
 *                             {@code layered} one hidden layer. With {@code k > 0}, a {@code gmlp} link may go from
 *                             any layer to any later one (skip links included) but not within a layer, which bounds
 *                             a network's depth, and so its query latency, by {@code k} hidden activations
 * @param evolveLinks          whether structure bits evolve (off: every possible link present)
 * @param evolveHidden         whether hidden-node markers evolve (off: every hidden node expressed)
 * @param evolveEpochs         whether the number of training epochs evolves (off: {@code training.maxEpochs})
 * @param evolveInitialStep    whether RPROP's initial step evolves (off: {@code training.initialStep})
 * @param evolveActivations    whether each node's activation function evolves among {@code activations}
 * @param evolveTemplates      whether the templates' gain parameters evolve (off: gain 1)
 * @param activations          the templates a node may use when activations evolve: not empty, no repeats
 * @param hiddenActivation     the hidden nodes' function when activations do not evolve
 * @param outputActivation     the output nodes' function when activations do not evolve
 * @param regularizationWeight {@code a2} of {@code F = a1/(1 + SSE_validation) + a2/(1 + links)}, {@code a1 = 1 - a2},
 *                             in [0, 1]
 * @param tournamentSize       individuals per tournament, in {@code [1, population]}
 * @param winProbability       probability that the fittest of a tournament wins (otherwise a random other one), in
 *                             (0, 1]
 * @param crossoverRate        probability that a pair of parents is recombined (two-point), in [0, 1]
 * @param mutationRate         per-bit flip probability in [0, 1]; empty means {@code 1 / genome length}
 * @param elitism              best individuals copied unchanged into the next generation, in
 *                             {@code [0, population - 1]}
 * @param lamarckian           whether offspring start from their first parent's trained weights
 * @param initialDensity       probability that a structure bit (and a hidden marker) is set in the initial
 *                             population, in [0, 1]: the first generation is a random population (the paper's
 *                             section 2.2), by default a dense one (0.95, docs/results.md says why); 1 makes it
 *                             copies of the fully connected network that evolution prunes (differing only in
 *                             their learn parameters)
 * @param minEpochs            the smallest number of epochs the epoch gene encodes, in [0, {@code training.maxEpochs}]
 *                             (the run configuration checks the upper bound)
 * @param epochBits            bits of the epoch gene, in [1, 20]
 * @param seed                 the evolution's random seed (the dataset has its own)
 */
public record EvolutionConfig(int generations, int population, int maxHidden, Connectivity connectivity,
                              int hiddenLayers, boolean evolveLinks, boolean evolveHidden, boolean evolveEpochs,
                              boolean evolveInitialStep, boolean evolveActivations, boolean evolveTemplates,
                              List<Activation> activations, Activation hiddenActivation, Activation outputActivation,
                              double regularizationWeight, int tournamentSize, double winProbability,
                              double crossoverRate, OptionalDouble mutationRate, int elitism, boolean lamarckian,
                              double initialDensity, int minEpochs, int epochBits, long seed) {

    /**
     * evojoint's defaults (the {@code evojoint} profile): Table I's budget and operators, with evojoint's choices
     * where the paper leaves one open or where issue 9's ablations found a better one: a dense first generation
     * (0.95), Lamarckian inheritance with one elite, and a genome that can express 30 hidden nodes instead of 20
     * (the same generations, networks and epochs: docs/family.md). {@link #TABLE_I} is the paper's.
     */
    public static final EvolutionConfig DEFAULT = new EvolutionConfig(50, 20, 30, Connectivity.GMLP, 0, true, true,
            true, false, false, false, List.of(Activation.LOGISTIC, Activation.TANH, Activation.IDENTITY),
            Activation.LOGISTIC, Activation.IDENTITY, 0.01, 2, 1.0, 0.8, OptionalDouble.empty(), 1, true, 0.95, 1, 9,
            1);

    /**
     * The {@code paper} profile's defaults: Table I's settings where it gives them (20 hidden nodes at most),
     * Darwinian inheritance without elitism as the paper describes its genetic algorithm, evojoint's choices
     * elsewhere (the first generation's density among them).
     */
    public static final EvolutionConfig TABLE_I = DEFAULT.toBuilder().maxHidden(20).elitism(0).lamarckian(false)
            .build();

    public EvolutionConfig {
        intIn("evolution.generations", generations, 1, 1_000_000);
        intIn("evolution.population", population, 2, 100_000);
        intIn("evolution.maxHidden", maxHidden, 0, 1000);
        present("evolution.connectivity", connectivity);
        intIn("evolution.hiddenLayers", hiddenLayers, 0, Math.max(1, maxHidden));
        activations = List.copyOf(allPresent("evolution.activations", activations));
        require(!activations.isEmpty(), "evolution.activations",
                "must be a non-empty list of functions (" + String.join(", ", Activation.labels()) + ")");
        for (int i = 0; i < activations.size(); i++) {
            require(activations.indexOf(activations.get(i)) == i, "evolution.activations[" + i + "]",
                    "repeats \"" + activations.get(i).label() + "\"");
        }
        present("evolution.hiddenActivation", hiddenActivation);
        present("evolution.outputActivation", outputActivation);
        numberIn("evolution.regularizationWeight", regularizationWeight, 0, 1);
        intIn("evolution.tournamentSize", tournamentSize, 1, population);
        numberIn("evolution.winProbability", winProbability, 0, 1);
        require(winProbability != 0, "evolution.winProbability", "must be greater than 0");
        numberIn("evolution.crossoverRate", crossoverRate, 0, 1);
        present("evolution.mutationRate", mutationRate);
        if (mutationRate.isPresent()) {
            numberIn("evolution.mutationRate", mutationRate.getAsDouble(), 0, 1);
        }
        intIn("evolution.elitism", elitism, 0, population - 1);
        numberIn("evolution.initialDensity", initialDensity, 0, 1);
        intIn("evolution.minEpochs", minEpochs, 0, TrainingConfig.MAX_EPOCHS);
        intIn("evolution.epochBits", epochBits, 1, 20);
    }

    /** The hidden layers of the genome: {@code hiddenLayers}, or its meaning when 0. */
    public int effectiveHiddenLayers() {
        if (hiddenLayers > 0) {
            return hiddenLayers;
        }
        return layered() ? 1 : Math.max(1, maxHidden);
    }

    public boolean layered() {
        return connectivity == Connectivity.LAYERED;
    }

    /** A builder starting from these values. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** A builder starting from {@link #DEFAULT}. */
    public static Builder builder() {
        return new Builder(DEFAULT);
    }

    /** Changes keys of an {@link EvolutionConfig} one at a time; {@link #build()} validates the result. */
    public static final class Builder {
        private int generations;
        private int population;
        private int maxHidden;
        private Connectivity connectivity;
        private int hiddenLayers;
        private boolean evolveLinks;
        private boolean evolveHidden;
        private boolean evolveEpochs;
        private boolean evolveInitialStep;
        private boolean evolveActivations;
        private boolean evolveTemplates;
        private List<Activation> activations;
        private Activation hiddenActivation;
        private Activation outputActivation;
        private double regularizationWeight;
        private int tournamentSize;
        private double winProbability;
        private double crossoverRate;
        private OptionalDouble mutationRate;
        private int elitism;
        private boolean lamarckian;
        private double initialDensity;
        private int minEpochs;
        private int epochBits;
        private long seed;

        private Builder(EvolutionConfig c) {
            generations = c.generations;
            population = c.population;
            maxHidden = c.maxHidden;
            connectivity = c.connectivity;
            hiddenLayers = c.hiddenLayers;
            evolveLinks = c.evolveLinks;
            evolveHidden = c.evolveHidden;
            evolveEpochs = c.evolveEpochs;
            evolveInitialStep = c.evolveInitialStep;
            evolveActivations = c.evolveActivations;
            evolveTemplates = c.evolveTemplates;
            activations = c.activations;
            hiddenActivation = c.hiddenActivation;
            outputActivation = c.outputActivation;
            regularizationWeight = c.regularizationWeight;
            tournamentSize = c.tournamentSize;
            winProbability = c.winProbability;
            crossoverRate = c.crossoverRate;
            mutationRate = c.mutationRate;
            elitism = c.elitism;
            lamarckian = c.lamarckian;
            initialDensity = c.initialDensity;
            minEpochs = c.minEpochs;
            epochBits = c.epochBits;
            seed = c.seed;
        }

        public Builder generations(int v) {
            generations = v;
            return this;
        }

        public Builder population(int v) {
            population = v;
            return this;
        }

        public Builder maxHidden(int v) {
            maxHidden = v;
            return this;
        }

        public Builder connectivity(Connectivity v) {
            connectivity = v;
            return this;
        }

        public Builder hiddenLayers(int v) {
            hiddenLayers = v;
            return this;
        }

        public Builder evolveLinks(boolean v) {
            evolveLinks = v;
            return this;
        }

        public Builder evolveHidden(boolean v) {
            evolveHidden = v;
            return this;
        }

        public Builder evolveEpochs(boolean v) {
            evolveEpochs = v;
            return this;
        }

        public Builder evolveInitialStep(boolean v) {
            evolveInitialStep = v;
            return this;
        }

        public Builder evolveActivations(boolean v) {
            evolveActivations = v;
            return this;
        }

        public Builder evolveTemplates(boolean v) {
            evolveTemplates = v;
            return this;
        }

        public Builder activations(List<Activation> v) {
            activations = v;
            return this;
        }

        public Builder hiddenActivation(Activation v) {
            hiddenActivation = v;
            return this;
        }

        public Builder outputActivation(Activation v) {
            outputActivation = v;
            return this;
        }

        public Builder regularizationWeight(double v) {
            regularizationWeight = v;
            return this;
        }

        public Builder tournamentSize(int v) {
            tournamentSize = v;
            return this;
        }

        public Builder winProbability(double v) {
            winProbability = v;
            return this;
        }

        public Builder crossoverRate(double v) {
            crossoverRate = v;
            return this;
        }

        public Builder mutationRate(OptionalDouble v) {
            mutationRate = v;
            return this;
        }

        public Builder elitism(int v) {
            elitism = v;
            return this;
        }

        public Builder lamarckian(boolean v) {
            lamarckian = v;
            return this;
        }

        public Builder initialDensity(double v) {
            initialDensity = v;
            return this;
        }

        public Builder minEpochs(int v) {
            minEpochs = v;
            return this;
        }

        public Builder epochBits(int v) {
            epochBits = v;
            return this;
        }

        public Builder seed(long v) {
            seed = v;
            return this;
        }

        /** The default mutation rate, {@code 1 / genome length}. */
        public Builder defaultMutationRate() {
            mutationRate = OptionalDouble.empty();
            return this;
        }

        public Builder mutationRate(double v) {
            mutationRate = OptionalDouble.of(v);
            return this;
        }

        public Builder activations(Activation... v) {
            activations = List.of(v);
            return this;
        }

        public EvolutionConfig build() {
            return new EvolutionConfig(generations, population, maxHidden, connectivity, hiddenLayers, evolveLinks,
                    evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations,
                    hiddenActivation, outputActivation, regularizationWeight, tournamentSize, winProbability,
                    crossoverRate, mutationRate, elitism, lamarckian, initialDensity, minEpochs, epochBits, seed);
        }
    }
}
