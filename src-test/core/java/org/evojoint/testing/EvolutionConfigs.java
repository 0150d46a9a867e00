package org.evojoint.testing;

import java.util.List;
import java.util.OptionalDouble;

import org.evojoint.config.Connectivity;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.network.Activation;

/**
 * Readable mutable fields for {@link EvolutionConfig}s, starting from the defaults, for generators that set one key
 * from another ({@code tournamentSize} from {@code population}); {@link EvolutionConfig.Builder} is for the rest.
 */
public final class EvolutionConfigs {

    public int generations, population, maxHidden;
    public Connectivity connectivity;
    public int hiddenLayers;
    public boolean evolveLinks, evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates;
    public List<Activation> activations;
    public Activation hiddenActivation, outputActivation;
    public double regularizationWeight;
    public int tournamentSize;
    public double winProbability, crossoverRate;
    public OptionalDouble mutationRate;
    public int elitism;
    public boolean lamarckian;
    public double initialDensity;
    public int minEpochs, epochBits;
    public long seed;

    private EvolutionConfigs(EvolutionConfig d) {
        generations = d.generations();
        population = d.population();
        maxHidden = d.maxHidden();
        connectivity = d.connectivity();
        hiddenLayers = d.hiddenLayers();
        evolveLinks = d.evolveLinks();
        evolveHidden = d.evolveHidden();
        evolveEpochs = d.evolveEpochs();
        evolveInitialStep = d.evolveInitialStep();
        evolveActivations = d.evolveActivations();
        evolveTemplates = d.evolveTemplates();
        activations = d.activations();
        hiddenActivation = d.hiddenActivation();
        outputActivation = d.outputActivation();
        regularizationWeight = d.regularizationWeight();
        tournamentSize = d.tournamentSize();
        winProbability = d.winProbability();
        crossoverRate = d.crossoverRate();
        mutationRate = d.mutationRate();
        elitism = d.elitism();
        lamarckian = d.lamarckian();
        initialDensity = d.initialDensity();
        minEpochs = d.minEpochs();
        epochBits = d.epochBits();
        seed = d.seed();
    }

    /** Starts from {@link EvolutionConfig#DEFAULT}. */
    public static EvolutionConfigs defaults() {
        return new EvolutionConfigs(EvolutionConfig.DEFAULT);
    }

    public static EvolutionConfigs from(EvolutionConfig c) {
        return new EvolutionConfigs(c);
    }

    public EvolutionConfig build() {
        return new EvolutionConfig(generations, population, maxHidden, connectivity, hiddenLayers, evolveLinks,
                evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations,
                hiddenActivation, outputActivation, regularizationWeight, tournamentSize, winProbability,
                crossoverRate, mutationRate, elitism, lamarckian, initialDensity, minEpochs, epochBits, seed);
    }
}
