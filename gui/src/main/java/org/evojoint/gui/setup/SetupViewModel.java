package org.evojoint.gui.setup;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;

import javafx.beans.Observable;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleLongProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.collections.ObservableMap;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.training.RpropVariant;

/**
 * The setup view's model: the run configuration being edited, one property per key the form edits, validated by
 * core after every change.
 *
 * <p>Keys the form does not edit are carried unchanged from the loaded configuration: every edit is applied to it
 * through core's builders, so the messages in {@link #errors()} are exactly the CLI's ({@code key: problem}).
 * Each section is built on its own, so a wrong value in one section does not hide a wrong value in another;
 * the rules between sections ({@code evolution.minEpochs <= training.maxEpochs}) are checked once every section
 * builds. Plain JavaFX properties, no toolkit: call it on the UI thread.
 */
public final class SetupViewModel {

    /** The configuration a new file starts from: a 45-degree cone around the limb, every other key default. */
    public static final RunConfig DEFAULT = new RunConfig("", "", Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 45),
            DatasetSpec.DEFAULT);

    private final StringProperty name = new SimpleStringProperty(this, "name");
    private final ObjectProperty<Vec3> limbAxis = new SimpleObjectProperty<>(this, "limbAxis");
    private final ObjectProperty<ConstraintConfig.Shape> shape = new SimpleObjectProperty<>(this, "shape");
    private final ObjectProperty<Vec3> coneCenter = new SimpleObjectProperty<>(this, "coneCenter");
    private final DoubleProperty coneRadiusDeg = new SimpleDoubleProperty(this, "coneRadiusDeg");
    private final ObjectProperty<Vec3> polygonCenter = new SimpleObjectProperty<>(this, "polygonCenter");
    private final ObservableList<Vec3> vertices = FXCollections.observableArrayList();

    private final ObjectProperty<SamplerSpec> sampler = new SimpleObjectProperty<>(this, "sampler");
    private final IntegerProperty train = new SimpleIntegerProperty(this, "train");
    private final IntegerProperty validation = new SimpleIntegerProperty(this, "validation");
    private final IntegerProperty test = new SimpleIntegerProperty(this, "test");
    private final ObjectProperty<HemisphereMode> hemisphere = new SimpleObjectProperty<>(this, "hemisphere");
    private final ObjectProperty<TargetKind> target = new SimpleObjectProperty<>(this, "target");
    private final ObjectProperty<InputMode> inputMode = new SimpleObjectProperty<>(this, "inputMode");
    /** Null: no balancing (the share is whatever the sampler gives). */
    private final ObjectProperty<Double> invalidShare = new SimpleObjectProperty<>(this, "invalidShare");
    private final LongProperty datasetSeed = new SimpleLongProperty(this, "datasetSeed");

    private final IntegerProperty generations = new SimpleIntegerProperty(this, "generations");
    private final IntegerProperty population = new SimpleIntegerProperty(this, "population");
    private final IntegerProperty maxHidden = new SimpleIntegerProperty(this, "maxHidden");
    private final IntegerProperty hiddenLayers = new SimpleIntegerProperty(this, "hiddenLayers");
    private final DoubleProperty initialDensity = new SimpleDoubleProperty(this, "initialDensity");
    private final DoubleProperty regularizationWeight = new SimpleDoubleProperty(this, "regularizationWeight");
    private final LongProperty evolutionSeed = new SimpleLongProperty(this, "evolutionSeed");

    private final IntegerProperty maxEpochs = new SimpleIntegerProperty(this, "maxEpochs");
    private final DoubleProperty initialStep = new SimpleDoubleProperty(this, "initialStep");
    private final DoubleProperty stopError = new SimpleDoubleProperty(this, "stopError");
    private final ObjectProperty<RpropVariant> algorithm = new SimpleObjectProperty<>(this, "algorithm");

    private final ObservableMap<String, String> errors = FXCollections.observableHashMap();
    private final ObservableMap<String, String> errorsView = FXCollections.unmodifiableObservableMap(errors);
    private final ReadOnlyBooleanWrapper valid = new ReadOnlyBooleanWrapper(this, "valid");
    private final ReadOnlyBooleanWrapper dirty = new ReadOnlyBooleanWrapper(this, "dirty");
    private final SimpleStringProperty fileError = new SimpleStringProperty(this, "fileError", "");

    private RunConfig loaded;     // the keys the form does not edit come from here
    private RunConfig current;    // the edited configuration when valid, else null
    private boolean applying;     // true while load() sets the properties: no validation, no dirty flag

    /** A model holding {@link #DEFAULT}. */
    public SetupViewModel() {
        Observable[] all = {name, limbAxis, shape, coneCenter, coneRadiusDeg, polygonCenter, vertices, sampler, train,
                validation, test, hemisphere, target, inputMode, invalidShare, datasetSeed, generations, population,
                maxHidden, hiddenLayers, initialDensity, regularizationWeight, evolutionSeed, maxEpochs, initialStep,
                stopError, algorithm};
        for (Observable o : all) {
            o.addListener(x -> edited());
        }
        show(DEFAULT);
    }

    /** Starts over from {@link #DEFAULT}, not dirty. */
    public void newDefault() {
        show(DEFAULT);
    }

    /**
     * Reads {@code file} as {@code evojoint} does. Returns false, leaving the model unchanged and setting
     * {@link #fileErrorProperty()} to a one-line message, if it cannot be read or is not a valid configuration.
     */
    public boolean load(Path file) {
        RunConfig c;
        try {
            c = ConfigReader.read(file);
        } catch (RuntimeException e) {
            fileError.set(ErrorMessages.of(e));
            return false;
        }
        show(c);
        return true;
    }

    /**
     * Writes the configuration to {@code file} atomically, as the CLI writes configuration files, every default
     * spelled out. Returns false (and sets {@link #fileErrorProperty()}) if it is invalid or cannot be written.
     */
    public boolean save(Path file) {
        if (current == null) {
            fileError.set("the configuration is not valid: " + String.join("; ", new java.util.TreeMap<>(errors).values()));
            return false;
        }
        try {
            AtomicFiles.writeString(file, ConfigWriter.toJsonString(current));
        } catch (RuntimeException e) {
            fileError.set(ErrorMessages.of(e));
            return false;
        }
        loaded = current;
        fileError.set("");
        dirty.set(false);
        return true;
    }

    /** The edited configuration, present only when it is valid. */
    public Optional<RunConfig> config() {
        return Optional.ofNullable(current);
    }

    private void show(RunConfig c) {
        applying = true;
        try {
            loaded = c;
            name.set(c.name());
            limbAxis.set(c.limbAxis());
            ConstraintConfig cc = c.constraint();
            shape.set(cc.shape());
            coneCenter.set(cc.center());
            polygonCenter.set(cc.center());
            // the other shape's keys start from this one's centre (and the default radius), for a switch of shape
            coneRadiusDeg.set(cc instanceof ConstraintConfig.Cone cone ? cone.radiusDeg()
                    : ((ConstraintConfig.Cone) DEFAULT.constraint()).radiusDeg());
            vertices.setAll(cc instanceof ConstraintConfig.Polygon p ? p.vertices() : List.of());
            DatasetSpec d = c.dataset();
            sampler.set(d.sampler());
            train.set(d.train());
            validation.set(d.validation());
            test.set(d.test());
            hemisphere.set(d.hemisphere());
            target.set(d.target());
            inputMode.set(d.inputMode());
            invalidShare.set(d.invalidShare().isPresent() ? d.invalidShare().getAsDouble() : null);
            datasetSeed.set(d.seed());
            EvolutionConfig e = c.evolution();
            generations.set(e.generations());
            population.set(e.population());
            maxHidden.set(e.maxHidden());
            hiddenLayers.set(e.hiddenLayers());
            initialDensity.set(e.initialDensity());
            regularizationWeight.set(e.regularizationWeight());
            evolutionSeed.set(e.seed());
            TrainingConfig t = c.training();
            maxEpochs.set(t.maxEpochs());
            initialStep.set(t.rprop().initialStep());
            stopError.set(t.stopError());
            algorithm.set(t.rprop().variant());
        } finally {
            applying = false;
        }
        fileError.set("");
        validate();
        dirty.set(false);
    }

    private void edited() {
        if (!applying) {
            dirty.set(true);
            validate();
        }
    }

    /** Builds each section alone, then the whole configuration if every section builds. */
    private void validate() {
        errors.clear();
        ConstraintConfig cc = section(() -> shape.get() == ConstraintConfig.Shape.POLYGON
                ? new ConstraintConfig.Polygon(polygonCenter.get(), new ArrayList<>(vertices))
                : new ConstraintConfig.Cone(coneCenter.get(), coneRadiusDeg.get()));
        DatasetSpec d = section(() -> {
            DatasetSpec.Builder b = loaded.dataset().toBuilder().sampler(sampler.get()).train(train.get())
                    .validation(validation.get()).test(test.get()).hemisphere(hemisphere.get()).target(target.get())
                    .inputMode(inputMode.get()).seed(datasetSeed.get());
            Double share = invalidShare.get();
            return (share == null ? b.unbalanced() : b.invalidShare(share)).build();
        });
        EvolutionConfig e = section(() -> loaded.evolution().toBuilder().generations(generations.get())
                .population(population.get()).maxHidden(maxHidden.get()).hiddenLayers(hiddenLayers.get())
                .initialDensity(initialDensity.get()).regularizationWeight(regularizationWeight.get())
                .seed(evolutionSeed.get()).build());
        TrainingConfig t = section(() -> loaded.training().toBuilder().maxEpochs(maxEpochs.get())
                .initialStep(initialStep.get()).stopError(stopError.get()).algorithm(algorithm.get()).build());
        // The top level (name, limb axis, the rules between sections) is checked with the loaded section in
        // place of a broken one, so that a wrong limb axis shows even while a section is wrong.
        RunConfig c = section(() -> loaded.toBuilder().name(name.get()).limbAxis(limbAxis.get())
                .constraint(cc != null ? cc : loaded.constraint()).dataset(d != null ? d : loaded.dataset())
                .evolution(e != null ? e : loaded.evolution()).training(t != null ? t : loaded.training()).build());
        current = errors.isEmpty() ? c : null;
        valid.set(current != null);
    }

    /** {@code build}'s value, or null with its problem recorded under its key (the first one wins). */
    private <T> T section(Supplier<T> build) {
        try {
            return build.get();
        } catch (InvalidValueException ex) {
            errors.putIfAbsent(ex.key(), ErrorMessages.of(ex));
            return null;
        }
    }

    /** Adds {@code v} as the last polygon vertex. */
    public void addVertex(Vec3 v) {
        vertices.add(v);
    }

    /** Removes the vertex at {@code i}; false if there is none. */
    public boolean removeVertex(int i) {
        if (i < 0 || i >= vertices.size()) {
            return false;
        }
        vertices.remove(i);
        return true;
    }

    /** Swaps the vertex at {@code i} with the one before it; false if it is the first or does not exist. */
    public boolean moveVertexUp(int i) {
        if (i <= 0 || i >= vertices.size()) {
            return false;
        }
        List<Vec3> swapped = new ArrayList<>(vertices);
        swapped.set(i, vertices.get(i - 1));
        swapped.set(i - 1, vertices.get(i));
        vertices.setAll(swapped); // one change, so no half-swapped polygon is validated
        return true;
    }

    /** Swaps the vertex at {@code i} with the one after it; false if it is the last or does not exist. */
    public boolean moveVertexDown(int i) {
        return moveVertexUp(i + 1);
    }

    /** Key ({@code dataset.train}) to the CLI's one-line message; empty when the configuration is valid. */
    public ObservableMap<String, String> errors() {
        return errorsView;
    }

    public ReadOnlyBooleanProperty validProperty() {
        return valid.getReadOnlyProperty();
    }

    /** True after an edit, false after {@link #load}, {@link #save} and {@link #newDefault}. */
    public ReadOnlyBooleanProperty dirtyProperty() {
        return dirty.getReadOnlyProperty();
    }

    /** The last load or save failure as one line, empty after a success. */
    public javafx.beans.property.ReadOnlyStringProperty fileErrorProperty() {
        return fileError;
    }

    public StringProperty nameProperty() { return name; }
    public ObjectProperty<Vec3> limbAxisProperty() { return limbAxis; }
    public ObjectProperty<ConstraintConfig.Shape> shapeProperty() { return shape; }
    public ObjectProperty<Vec3> coneCenterProperty() { return coneCenter; }
    public DoubleProperty coneRadiusDegProperty() { return coneRadiusDeg; }
    public ObjectProperty<Vec3> polygonCenterProperty() { return polygonCenter; }
    /** The polygon's vertices in order; edit them here or with the vertex methods. */
    public ObservableList<Vec3> vertices() { return vertices; }
    public ObjectProperty<SamplerSpec> samplerProperty() { return sampler; }
    public IntegerProperty trainProperty() { return train; }
    public IntegerProperty validationProperty() { return validation; }
    public IntegerProperty testProperty() { return test; }
    public ObjectProperty<HemisphereMode> hemisphereProperty() { return hemisphere; }
    public ObjectProperty<TargetKind> targetProperty() { return target; }
    public ObjectProperty<InputMode> inputModeProperty() { return inputMode; }
    public ObjectProperty<Double> invalidShareProperty() { return invalidShare; }
    public LongProperty datasetSeedProperty() { return datasetSeed; }
    public IntegerProperty generationsProperty() { return generations; }
    public IntegerProperty populationProperty() { return population; }
    public IntegerProperty maxHiddenProperty() { return maxHidden; }
    public IntegerProperty hiddenLayersProperty() { return hiddenLayers; }
    public DoubleProperty initialDensityProperty() { return initialDensity; }
    public DoubleProperty regularizationWeightProperty() { return regularizationWeight; }
    public LongProperty evolutionSeedProperty() { return evolutionSeed; }
    public IntegerProperty maxEpochsProperty() { return maxEpochs; }
    public DoubleProperty initialStepProperty() { return initialStep; }
    public DoubleProperty stopErrorProperty() { return stopError; }
    public ObjectProperty<RpropVariant> algorithmProperty() { return algorithm; }
}
