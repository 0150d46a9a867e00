package org.evojoint.gui.setup;

import java.util.List;

import javafx.beans.Observable;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleLongProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;

import org.evojoint.config.Connectivity;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.network.Activation;

/**
 * Every key of the {@code evolution} section as a property, for {@link SetupViewModel}. {@link #show} sets them
 * from a section and {@link #build} makes the section from them through core's builder, which checks them with
 * the CLI's messages.
 */
public final class EvolutionFields {

    private final IntegerProperty generations = new SimpleIntegerProperty(this, "generations");
    private final IntegerProperty population = new SimpleIntegerProperty(this, "population");
    private final IntegerProperty maxHidden = new SimpleIntegerProperty(this, "maxHidden");
    private final ObjectProperty<Connectivity> connectivity = new SimpleObjectProperty<>(this, "connectivity");
    private final IntegerProperty hiddenLayers = new SimpleIntegerProperty(this, "hiddenLayers");
    private final BooleanProperty evolveLinks = new SimpleBooleanProperty(this, "evolveLinks");
    private final BooleanProperty evolveHidden = new SimpleBooleanProperty(this, "evolveHidden");
    private final BooleanProperty evolveEpochs = new SimpleBooleanProperty(this, "evolveEpochs");
    private final BooleanProperty evolveInitialStep = new SimpleBooleanProperty(this, "evolveInitialStep");
    private final BooleanProperty evolveActivations = new SimpleBooleanProperty(this, "evolveActivations");
    private final BooleanProperty evolveTemplates = new SimpleBooleanProperty(this, "evolveTemplates");
    private final ObservableList<Activation> activations = FXCollections.observableArrayList();
    private final ObjectProperty<Activation> hiddenActivation = new SimpleObjectProperty<>(this, "hiddenActivation");
    private final ObjectProperty<Activation> outputActivation = new SimpleObjectProperty<>(this, "outputActivation");
    private final DoubleProperty regularizationWeight = new SimpleDoubleProperty(this, "regularizationWeight");
    private final IntegerProperty tournamentSize = new SimpleIntegerProperty(this, "tournamentSize");
    private final DoubleProperty winProbability = new SimpleDoubleProperty(this, "winProbability");
    private final DoubleProperty crossoverRate = new SimpleDoubleProperty(this, "crossoverRate");
    /** Null: the default, {@code 1 / genome length}. */
    private final ObjectProperty<Double> mutationRate = new SimpleObjectProperty<>(this, "mutationRate");
    private final IntegerProperty elitism = new SimpleIntegerProperty(this, "elitism");
    private final BooleanProperty lamarckian = new SimpleBooleanProperty(this, "lamarckian");
    private final DoubleProperty initialDensity = new SimpleDoubleProperty(this, "initialDensity");
    private final IntegerProperty minEpochs = new SimpleIntegerProperty(this, "minEpochs");
    private final IntegerProperty epochBits = new SimpleIntegerProperty(this, "epochBits");
    private final LongProperty seed = new SimpleLongProperty(this, "seed");

    EvolutionFields() {
    }

    /** Every property, for a listener on all of them. */
    List<Observable> observables() {
        return List.of(generations, population, maxHidden, connectivity, hiddenLayers, evolveLinks, evolveHidden,
                evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations, hiddenActivation,
                outputActivation, regularizationWeight, tournamentSize, winProbability, crossoverRate, mutationRate,
                elitism, lamarckian, initialDensity, minEpochs, epochBits, seed);
    }

    void show(EvolutionConfig e) {
        generations.set(e.generations());
        population.set(e.population());
        maxHidden.set(e.maxHidden());
        connectivity.set(e.connectivity());
        hiddenLayers.set(e.hiddenLayers());
        evolveLinks.set(e.evolveLinks());
        evolveHidden.set(e.evolveHidden());
        evolveEpochs.set(e.evolveEpochs());
        evolveInitialStep.set(e.evolveInitialStep());
        evolveActivations.set(e.evolveActivations());
        evolveTemplates.set(e.evolveTemplates());
        activations.setAll(e.activations());
        hiddenActivation.set(e.hiddenActivation());
        outputActivation.set(e.outputActivation());
        regularizationWeight.set(e.regularizationWeight());
        tournamentSize.set(e.tournamentSize());
        winProbability.set(e.winProbability());
        crossoverRate.set(e.crossoverRate());
        mutationRate.set(e.mutationRate().isPresent() ? e.mutationRate().getAsDouble() : null);
        elitism.set(e.elitism());
        lamarckian.set(e.lamarckian());
        initialDensity.set(e.initialDensity());
        minEpochs.set(e.minEpochs());
        epochBits.set(e.epochBits());
        seed.set(e.seed());
    }

    /** The section these properties describe; throws core's exception for the first key out of range. */
    EvolutionConfig build() {
        EvolutionConfig.Builder b = EvolutionConfig.builder().generations(generations.get())
                .population(population.get()).maxHidden(maxHidden.get()).connectivity(connectivity.get())
                .hiddenLayers(hiddenLayers.get()).evolveLinks(evolveLinks.get()).evolveHidden(evolveHidden.get())
                .evolveEpochs(evolveEpochs.get()).evolveInitialStep(evolveInitialStep.get())
                .evolveActivations(evolveActivations.get()).evolveTemplates(evolveTemplates.get())
                .activations(List.copyOf(activations)).hiddenActivation(hiddenActivation.get())
                .outputActivation(outputActivation.get()).regularizationWeight(regularizationWeight.get())
                .tournamentSize(tournamentSize.get()).winProbability(winProbability.get())
                .crossoverRate(crossoverRate.get()).elitism(elitism.get()).lamarckian(lamarckian.get())
                .initialDensity(initialDensity.get()).minEpochs(minEpochs.get()).epochBits(epochBits.get())
                .seed(seed.get());
        Double rate = mutationRate.get();
        return (rate == null ? b.defaultMutationRate() : b.mutationRate(rate)).build();
    }

    public IntegerProperty generationsProperty() { return generations; }
    public IntegerProperty populationProperty() { return population; }
    public IntegerProperty maxHiddenProperty() { return maxHidden; }
    public ObjectProperty<Connectivity> connectivityProperty() { return connectivity; }
    public IntegerProperty hiddenLayersProperty() { return hiddenLayers; }
    public BooleanProperty evolveLinksProperty() { return evolveLinks; }
    public BooleanProperty evolveHiddenProperty() { return evolveHidden; }
    public BooleanProperty evolveEpochsProperty() { return evolveEpochs; }
    public BooleanProperty evolveInitialStepProperty() { return evolveInitialStep; }
    public BooleanProperty evolveActivationsProperty() { return evolveActivations; }
    public BooleanProperty evolveTemplatesProperty() { return evolveTemplates; }
    /** The templates for evolved activations, in order (the file's order). */
    public ObservableList<Activation> activations() { return activations; }
    public ObjectProperty<Activation> hiddenActivationProperty() { return hiddenActivation; }
    public ObjectProperty<Activation> outputActivationProperty() { return outputActivation; }
    public DoubleProperty regularizationWeightProperty() { return regularizationWeight; }
    public IntegerProperty tournamentSizeProperty() { return tournamentSize; }
    public DoubleProperty winProbabilityProperty() { return winProbability; }
    public DoubleProperty crossoverRateProperty() { return crossoverRate; }
    /** The per-bit flip probability; null for the default, {@code 1 / genome length}. */
    public ObjectProperty<Double> mutationRateProperty() { return mutationRate; }
    public IntegerProperty elitismProperty() { return elitism; }
    public BooleanProperty lamarckianProperty() { return lamarckian; }
    public DoubleProperty initialDensityProperty() { return initialDensity; }
    public IntegerProperty minEpochsProperty() { return minEpochs; }
    public IntegerProperty epochBitsProperty() { return epochBits; }
    public LongProperty seedProperty() { return seed; }
}
