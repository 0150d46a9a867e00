package org.evojoint.testing;

import java.util.List;

import org.evojoint.config.EvolutionConfig;
import org.evojoint.network.Activation;

/** A builder for {@link EvolutionConfig}s that starts from the defaults (the record has 25 components). */
public final class EvolutionConfigs {

    public int generations, population, maxHidden;
    public String connectivity;
    public int hiddenLayers;
    public boolean evolveLinks, evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates;
    public List<Activation> activations;
    public Activation hiddenActivation, outputActivation;
    public double regularizationWeight;
    public int tournamentSize;
    public double winProbability, crossoverRate, mutationRate;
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
