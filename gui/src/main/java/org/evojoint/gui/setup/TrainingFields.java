package org.evojoint.gui.setup;

import java.util.List;
import java.util.Optional;

import javafx.beans.Observable;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.TrainingConfig;
import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;

/**
 * Every key of the {@code training} section as a property, for {@link SetupViewModel}. {@link #show} sets them
 * from a section and {@link #build} makes the section from them through core's builder, which checks them with
 * the CLI's messages.
 */
public final class TrainingFields {

    private final ObjectProperty<RpropVariant> algorithm = new SimpleObjectProperty<>(this, "algorithm");
    private final DoubleProperty etaPlus = new SimpleDoubleProperty(this, "etaPlus");
    private final DoubleProperty etaMinus = new SimpleDoubleProperty(this, "etaMinus");
    private final DoubleProperty initialStep = new SimpleDoubleProperty(this, "initialStep");
    private final DoubleProperty minStep = new SimpleDoubleProperty(this, "minStep");
    private final DoubleProperty maxStep = new SimpleDoubleProperty(this, "maxStep");
    private final IntegerProperty maxEpochs = new SimpleIntegerProperty(this, "maxEpochs");
    private final DoubleProperty stopError = new SimpleDoubleProperty(this, "stopError");
    private final ObjectProperty<StopMeasure> stopMeasure = new SimpleObjectProperty<>(this, "stopMeasure");
    private final ObjectProperty<WeightInit> weightInit = new SimpleObjectProperty<>(this, "weightInit");
    private final DoubleProperty initRange = new SimpleDoubleProperty(this, "initRange");
    private final IntegerProperty hidden = new SimpleIntegerProperty(this, "hidden");
    /** {@code training.deadZone.percentile}; null: no dead zone. */
    private final ObjectProperty<Double> deadZonePercentile = new SimpleObjectProperty<>(this, "deadZonePercentile");
    /** {@code training.deadZone.ratio}, kept while there is no zone (the file has it only with one). */
    private final DoubleProperty deadZoneRatio = new SimpleDoubleProperty(this, "deadZoneRatio");
    /** {@code training.deadZone.validPatterns}, kept while there is no zone as the ratio is. */
    private final IntegerProperty deadZoneValidPatterns = new SimpleIntegerProperty(this, "deadZoneValidPatterns");

    TrainingFields() {
    }

    /** Every property, for a listener on all of them. */
    List<Observable> observables() {
        return List.of(algorithm, etaPlus, etaMinus, initialStep, minStep, maxStep, maxEpochs, stopError, stopMeasure,
                weightInit, initRange, hidden, deadZonePercentile, deadZoneRatio, deadZoneValidPatterns);
    }

    void show(TrainingConfig t) {
        deadZonePercentile.set(t.deadZone().map(DeadZoneSpec::percentile).orElse(null));
        deadZoneRatio.set(t.deadZone().map(DeadZoneSpec::ratio).orElse(DeadZoneSpec.DEFAULT.ratio()));
        deadZoneValidPatterns.set(t.deadZone().map(DeadZoneSpec::validPatterns)
                .orElse(DeadZoneSpec.DEFAULT.validPatterns()));
        RpropSettings r = t.rprop();
        algorithm.set(r.variant());
        etaPlus.set(r.etaPlus());
        etaMinus.set(r.etaMinus());
        initialStep.set(r.initialStep());
        minStep.set(r.minStep());
        maxStep.set(r.maxStep());
        maxEpochs.set(t.maxEpochs());
        stopError.set(t.stopError());
        stopMeasure.set(t.stopMeasure());
        weightInit.set(t.weightInit());
        initRange.set(t.initRange());
        hidden.set(t.hidden());
    }

    /** The section these properties describe; throws core's exception for the first key out of range. */
    TrainingConfig build() {
        return TrainingConfig.builder().algorithm(algorithm.get()).etaPlus(etaPlus.get()).etaMinus(etaMinus.get())
                .initialStep(initialStep.get()).minStep(minStep.get()).maxStep(maxStep.get())
                .maxEpochs(maxEpochs.get()).stopError(stopError.get()).stopMeasure(stopMeasure.get())
                .weightInit(weightInit.get()).initRange(initRange.get()).hidden(hidden.get())
                .deadZone(deadZonePercentile.get() == null ? Optional.empty()
                        : Optional.of(new DeadZoneSpec(deadZonePercentile.get(), deadZoneRatio.get(),
                                deadZoneValidPatterns.get())))
                .build();
    }

    public ObjectProperty<RpropVariant> algorithmProperty() { return algorithm; }
    public DoubleProperty etaPlusProperty() { return etaPlus; }
    public DoubleProperty etaMinusProperty() { return etaMinus; }
    public DoubleProperty initialStepProperty() { return initialStep; }
    public DoubleProperty minStepProperty() { return minStep; }
    public DoubleProperty maxStepProperty() { return maxStep; }
    public IntegerProperty maxEpochsProperty() { return maxEpochs; }
    public DoubleProperty stopErrorProperty() { return stopError; }
    public ObjectProperty<StopMeasure> stopMeasureProperty() { return stopMeasure; }
    public ObjectProperty<WeightInit> weightInitProperty() { return weightInit; }
    public DoubleProperty initRangeProperty() { return initRange; }
    public IntegerProperty hiddenProperty() { return hidden; }
    /** Where the dead zone starts, a percentile of the network's turns of valid patterns; null for no zone. */
    public ObjectProperty<Double> deadZonePercentileProperty() { return deadZonePercentile; }
    /** The dead zone's end over its start; used only with a percentile. */
    public DoubleProperty deadZoneRatioProperty() { return deadZoneRatio; }
    /** How many valid patterns the zone is calibrated on, 0 for the validation split's; only with a percentile. */
    public IntegerProperty deadZoneValidPatternsProperty() { return deadZoneValidPatterns; }
}
