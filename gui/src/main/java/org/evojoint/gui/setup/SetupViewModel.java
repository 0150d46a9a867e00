package org.evojoint.gui.setup;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Supplier;

import javafx.beans.Observable;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.ReadOnlyIntegerProperty;
import javafx.beans.property.ReadOnlyIntegerWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.SimpleDoubleProperty;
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
import org.evojoint.dataset.TargetKind;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.training.RpropVariant;

/**
 * The setup view's model: the run configuration being edited, one property per key of docs/configuration.md
 * (the sections' keys in {@link #dataset()}, {@link #evolution()} and {@link #training()}), validated by core
 * after every change.
 *
 * <p>Every edit is applied through core's builders, so the messages in {@link #errors()} are exactly the CLI's
 * ({@code key: problem}). Each section is built on its own, so a wrong value in one section does not hide a wrong
 * value in another; the rules between sections ({@code evolution.minEpochs <= training.maxEpochs}) are checked
 * once every section builds. Texts typed in a form go through the {@code commit...} methods, which read them as
 * the CLI reads the key's value in a file and report a text that is not one under its key, in the same map.
 * Plain JavaFX properties, no toolkit: call it on the UI thread.
 */
public final class SetupViewModel {

    /** The configuration a new file starts from: a 45-degree cone around the limb, every other key default. */
    public static final RunConfig DEFAULT = new RunConfig("", "", Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 45),
            DatasetSpec.DEFAULT);

    private final StringProperty name = new SimpleStringProperty(this, "name");
    private final StringProperty description = new SimpleStringProperty(this, "description");
    private final ObjectProperty<Vec3> limbAxis = new SimpleObjectProperty<>(this, "limbAxis");
    private final ObjectProperty<ConstraintConfig.Shape> shape = new SimpleObjectProperty<>(this, "shape");
    private final ObjectProperty<Vec3> coneCenter = new SimpleObjectProperty<>(this, "coneCenter");
    private final DoubleProperty coneRadiusDeg = new SimpleDoubleProperty(this, "coneRadiusDeg");
    private final ObjectProperty<Vec3> polygonCenter = new SimpleObjectProperty<>(this, "polygonCenter");
    private final ObservableList<Vec3> vertices = FXCollections.observableArrayList();

    private final DatasetFields dataset = new DatasetFields();
    private final EvolutionFields evolution = new EvolutionFields();
    private final TrainingFields training = new TrainingFields();

    private final ObservableMap<String, String> errors = FXCollections.observableHashMap();
    private final ObservableMap<String, String> errorsView = FXCollections.unmodifiableObservableMap(errors);
    private final ReadOnlyBooleanWrapper valid = new ReadOnlyBooleanWrapper(this, "valid");
    private final ReadOnlyBooleanWrapper dirty = new ReadOnlyBooleanWrapper(this, "dirty");
    private final SimpleStringProperty fileError = new SimpleStringProperty(this, "fileError", "");
    private final ReadOnlyIntegerWrapper replaced = new ReadOnlyIntegerWrapper(this, "replaced");
    /** Texts that are not a value of their key (typed in a field, never committed), by key. */
    private final Map<String, String> parseErrors = new LinkedHashMap<>();

    private RunConfig loaded;     // stands in for a section that does not build, to check the others
    private RunConfig current;    // the edited configuration when valid, else null
    private boolean applying;     // true while a load or a reset sets properties: one validation after

    /** A model holding {@link #DEFAULT}. */
    public SetupViewModel() {
        List<Observable> all = new ArrayList<>(List.of(name, description, limbAxis, shape, coneCenter,
                coneRadiusDeg, polygonCenter, vertices));
        all.addAll(dataset.observables());
        all.addAll(evolution.observables());
        all.addAll(training.observables());
        // a refused vertex text names an index that an edit of the list may move: drop it before validating
        vertices.addListener((Observable x) -> parseErrors.keySet().removeIf(k -> k.startsWith("constraint.vertices[")));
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
            parseErrors.clear();
            limbAxis.set(c.limbAxis());
            ConstraintConfig cc = c.constraint();
            shape.set(cc.shape());
            coneCenter.set(cc.center());
            polygonCenter.set(cc.center());
            // the other shape's keys start from this one's centre (and the default radius), for a switch of shape
            coneRadiusDeg.set(cc instanceof ConstraintConfig.Cone cone ? cone.radiusDeg()
                    : ((ConstraintConfig.Cone) DEFAULT.constraint()).radiusDeg());
            vertices.setAll(cc instanceof ConstraintConfig.Polygon p ? p.vertices() : List.of());
            name.set(c.name());
            description.set(c.description());
            dataset.show(c.dataset());
            evolution.show(c.evolution());
            training.show(c.training());
        } finally {
            applying = false;
        }
        fileError.set("");
        validate();
        dirty.set(false);
        replaced.set(replaced.get() + 1);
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
        errors.putAll(parseErrors); // a refused text wins over what core says of the value still committed
        ConstraintConfig cc = section(() -> shape.get() == ConstraintConfig.Shape.POLYGON
                ? new ConstraintConfig.Polygon(polygonCenter.get(), new ArrayList<>(vertices))
                : new ConstraintConfig.Cone(coneCenter.get(), coneRadiusDeg.get()));
        DatasetSpec d = section(dataset::build);
        EvolutionConfig e = section(evolution::build);
        TrainingConfig t = section(training::build);
        // The top level (name, limb axis, the rules between sections) is checked with the loaded section in
        // place of a broken one, so that a wrong limb axis shows even while a section is wrong.
        RunConfig c = section(() -> loaded.toBuilder().name(name.get()).description(description.get())
                .limbAxis(limbAxis.get()).constraint(cc != null ? cc : loaded.constraint())
                .dataset(d != null ? d : loaded.dataset()).evolution(e != null ? e : loaded.evolution())
                .training(t != null ? t : loaded.training()).build());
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

    /** Inserts {@code v} as the polygon vertex at {@code i} (clamped to the list), the later ones moving down. */
    public void insertVertex(int i, Vec3 v) {
        vertices.add(Math.max(0, Math.min(i, vertices.size())), v);
    }

    /**
     * Inserts a vertex at {@code i} (clamped to the list) halfway along the edge it splits, from the vertex before
     * it to the one now at {@code i}, so that a simple polygon stays simple. With fewer than two vertices it starts
     * a triangle 30 degrees around the polygon's centre.
     */
    public void insertMidpointVertex(int i) {
        int n = vertices.size();
        int at = Math.max(0, Math.min(i, n));
        Vec3 v = null;
        if (n >= 2) {
            Vec3 a = vertices.get((at - 1 + n) % n), b = vertices.get(at % n);
            if (a.isFinite() && b.isFinite() && a.norm() > 0 && b.norm() > 0) {
                Vec3 mid = a.normalize().plus(b.normalize());
                v = mid.norm() > 1e-9 ? mid.normalize() : a.normalize().anyPerpendicular();
            }
        }
        if (v == null) {
            Vec3 c = polygonCenter.get();
            c = c != null && c.isFinite() && c.norm() > 0 ? c.normalize() : Vec3.Y;
            Vec3 t1 = c.anyPerpendicular(), t2 = c.cross(t1);
            double phi = 2 * Math.PI * n / 3, r = Math.toRadians(30);
            v = c.times(Math.cos(r)).plus(t1.times(Math.cos(phi) * Math.sin(r))).plus(t2.times(Math.sin(phi) * Math.sin(r)));
        }
        vertices.add(at, v);
    }

    /** Replaces the vertex at {@code i}; false if there is none. */
    public boolean setVertex(int i, Vec3 v) {
        if (i < 0 || i >= vertices.size()) {
            return false;
        }
        vertices.set(i, v);
        return true;
    }

    /**
     * Sets component {@code axis} (0 x, 1 y, 2 z) of the vertex at {@code i} from a typed text; false, recording the
     * CLI's message under {@code constraint.vertices[i]}, if the text is not a number (or there is no such vertex).
     */
    public boolean commitVertexComponent(int i, int axis, String text) {
        if (i < 0 || i >= vertices.size() || axis < 0 || axis > 2) {
            return false;
        }
        double[] c = vertices.get(i).toArray();
        String[] texts = {TextValues.format(c[0]), TextValues.format(c[1]), TextValues.format(c[2])};
        texts[axis] = text;
        String key = "constraint.vertices[" + i + "]";
        return commit(key, () -> setVertex(i, TextValues.vector(key, texts[0], texts[1], texts[2])));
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

    // Typed texts. Each parses the text as the CLI reads the key's value in a file and sets the property; when the
    // text is not such a value, it leaves the property as it was and records the CLI's message under the key until
    // the next commit of that key, a load or a reset, so that the configuration is not valid while a field shows
    // a text that was not taken.

    /** Commits {@code text} as the integer at {@code key}; false (with the message in {@link #errors()}) if it is none. */
    public boolean commitInt(String key, String text, IntegerProperty target) {
        return commit(key, () -> target.set(TextValues.int32(key, text)));
    }

    /** Commits {@code text} as the 64-bit integer at {@code key}; false if it is none. */
    public boolean commitLong(String key, String text, LongProperty target) {
        return commit(key, () -> target.set(TextValues.integer(key, text)));
    }

    /** Commits {@code text} as the number at {@code key}; false if it is none. */
    public boolean commitNumber(String key, String text, DoubleProperty target) {
        return commit(key, () -> target.set(TextValues.number(key, text)));
    }

    /** Commits {@code text} as the optional number at {@code key}, blank (or {@code null}) for none; false if invalid. */
    public boolean commitOptionalNumber(String key, String text, ObjectProperty<Double> target) {
        return commit(key, () -> target.set(TextValues.optionalNumber(key, text)));
    }

    /** Commits three component texts as the direction at {@code key}; false if one is not a number. */
    public boolean commitDirection(String key, String x, String y, String z, ObjectProperty<Vec3> target) {
        return commit(key, () -> target.set(TextValues.vector(key, x, y, z)));
    }

    private boolean commit(String key, Runnable parseAndSet) {
        try {
            parseErrors.remove(key);
            parseAndSet.run();
            validate(); // the value may be unchanged, and then no listener ran to drop the old message
            return true;
        } catch (InvalidValueException ex) {
            parseErrors.put(key, ErrorMessages.of(ex));
            validate();
            return false;
        }
    }

    // Resets: a section back to its defaults (Table I's for evolution and training), one edit.

    /** The {@code dataset} section's defaults ({@link DatasetSpec#DEFAULT}). */
    public void resetDataset() {
        reset("dataset.", () -> dataset.show(DatasetSpec.DEFAULT));
    }

    /** The {@code evolution} section's defaults: Table I where the paper gives a value. */
    public void resetEvolution() {
        reset("evolution.", () -> evolution.show(EvolutionConfig.DEFAULT));
    }

    /** The {@code training} section's defaults: Table I where the paper gives a value. */
    public void resetTraining() {
        reset("training.", () -> training.show(TrainingConfig.DEFAULT));
    }

    private void reset(String prefix, Runnable show) {
        applying = true;
        try {
            show.run();
        } finally {
            applying = false;
        }
        parseErrors.keySet().removeIf(k -> k.startsWith(prefix));
        dirty.set(true);
        validate();
        replaced.set(replaced.get() + 1);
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
    public ReadOnlyStringProperty fileErrorProperty() {
        return fileError;
    }

    /**
     * Counts the times values were replaced wholesale (a load, a new default, a reset), which also drops the refused
     * texts: a form shows every property again then, even one whose value did not change.
     */
    public ReadOnlyIntegerProperty replacedProperty() {
        return replaced.getReadOnlyProperty();
    }

    /** Every key of the {@code dataset} section. */
    public DatasetFields dataset() { return dataset; }
    /** Every key of the {@code evolution} section. */
    public EvolutionFields evolution() { return evolution; }
    /** Every key of the {@code training} section. */
    public TrainingFields training() { return training; }

    public StringProperty nameProperty() { return name; }
    public StringProperty descriptionProperty() { return description; }
    public ObjectProperty<Vec3> limbAxisProperty() { return limbAxis; }
    public ObjectProperty<ConstraintConfig.Shape> shapeProperty() { return shape; }
    public ObjectProperty<Vec3> coneCenterProperty() { return coneCenter; }
    public DoubleProperty coneRadiusDegProperty() { return coneRadiusDeg; }
    public ObjectProperty<Vec3> polygonCenterProperty() { return polygonCenter; }
    /** The polygon's vertices in order; edit them here or with the vertex methods. */
    public ObservableList<Vec3> vertices() { return vertices; }
    // the dataset, evolution and training keys the first version of this model had, kept as shortcuts
    public IntegerProperty trainProperty() { return dataset.trainProperty(); }
    public IntegerProperty validationProperty() { return dataset.validationProperty(); }
    public IntegerProperty testProperty() { return dataset.testProperty(); }
    public ObjectProperty<HemisphereMode> hemisphereProperty() { return dataset.hemisphereProperty(); }
    public ObjectProperty<TargetKind> targetProperty() { return dataset.targetProperty(); }
    public ObjectProperty<InputMode> inputModeProperty() { return dataset.inputModeProperty(); }
    public ObjectProperty<Double> invalidShareProperty() { return dataset.invalidShareProperty(); }
    public LongProperty datasetSeedProperty() { return dataset.seedProperty(); }
    public IntegerProperty generationsProperty() { return evolution.generationsProperty(); }
    public IntegerProperty populationProperty() { return evolution.populationProperty(); }
    public IntegerProperty maxHiddenProperty() { return evolution.maxHiddenProperty(); }
    public IntegerProperty hiddenLayersProperty() { return evolution.hiddenLayersProperty(); }
    public DoubleProperty initialDensityProperty() { return evolution.initialDensityProperty(); }
    public DoubleProperty regularizationWeightProperty() { return evolution.regularizationWeightProperty(); }
    public LongProperty evolutionSeedProperty() { return evolution.seedProperty(); }
    public IntegerProperty maxEpochsProperty() { return training.maxEpochsProperty(); }
    public DoubleProperty initialStepProperty() { return training.initialStepProperty(); }
    public DoubleProperty stopErrorProperty() { return training.stopErrorProperty(); }
    public ObjectProperty<RpropVariant> algorithmProperty() { return training.algorithmProperty(); }
}
