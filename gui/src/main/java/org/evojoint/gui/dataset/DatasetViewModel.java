package org.evojoint.gui.dataset;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyBooleanWrapper;
import javafx.beans.property.ReadOnlyObjectProperty;
import javafx.beans.property.ReadOnlyObjectWrapper;
import javafx.beans.property.ReadOnlyStringProperty;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.beans.property.SimpleObjectProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.shown.ShownDataset;

/**
 * The dataset view's model: for the shown dataset, the valid, invalid and excluded counts per split, and the PCA
 * of the chosen patterns (core's {@link Pca}, computed on the background and shown through the UI thread; a
 * result for a dataset or choice that has since changed is dropped). The numbers are those {@code evojoint
 * dataset} and {@code evojoint pca --split} print for the same patterns.
 */
public final class DatasetViewModel {

    static final String NO_DATASET = "No dataset: open a configuration or a run directory.";

    private final ObjectProperty<ShownDataset> dataset;
    private final UiThread ui;
    private final Background background;
    private final ObjectProperty<PatternChoice> patterns = new SimpleObjectProperty<>(this, "patterns", PatternChoice.ALL);
    private final ObservableList<SplitCounts> counts = FXCollections.observableArrayList();
    private final ObservableList<PcaRow> components = FXCollections.observableArrayList();
    private final ObservableList<SplitCounts> countsView = FXCollections.unmodifiableObservableList(counts);
    private final ObservableList<PcaRow> componentsView = FXCollections.unmodifiableObservableList(components);
    private final ReadOnlyObjectWrapper<Pca> pca = new ReadOnlyObjectWrapper<>(this, "pca");
    private final ReadOnlyStringWrapper title = new ReadOnlyStringWrapper(this, "title", NO_DATASET);
    private final ReadOnlyStringWrapper summary = new ReadOnlyStringWrapper(this, "summary", "");
    private final ReadOnlyStringWrapper message = new ReadOnlyStringWrapper(this, "message", "");
    private final ReadOnlyBooleanWrapper busy = new ReadOnlyBooleanWrapper(this, "busy");
    /** Bumped by every change; a background result carrying an older value is stale. */
    private long request;

    /** A model of the dataset {@code dataset} holds, posting to {@code ui} and computing on {@code background}. */
    public DatasetViewModel(ObjectProperty<ShownDataset> dataset, UiThread ui, Background background) {
        this.dataset = dataset;
        this.ui = ui;
        this.background = background;
        dataset.addListener((o, was, now) -> showDataset());
        patterns.addListener((o, was, now) -> computePca());
        showDataset();
    }

    private void showDataset() {
        ShownDataset shown = dataset.get();
        counts.clear();
        if (shown == null) {
            title.set(NO_DATASET);
        } else {
            Dataset d = shown.dataset();
            List<SplitCounts> rows = new ArrayList<>();
            int patternsAll = 0, invalidAll = 0;
            for (Split s : Split.values()) {
                SplitCounts c = SplitCounts.of(s.label(), d.split(s), d.excluded(s));
                rows.add(c);
                patternsAll += c.patterns();
                invalidAll += c.invalid();
            }
            rows.add(new SplitCounts("all", patternsAll, invalidAll, d.totalExcluded()));
            counts.setAll(rows);
            title.set("Dataset of " + shown.label() + ": " + shown.joint().constraint());
        }
        computePca();
    }

    private void computePca() {
        long id = ++request;
        pca.set(null);
        components.clear();
        summary.set("");
        ShownDataset shown = dataset.get();
        PatternChoice choice = patterns.get() == null ? PatternChoice.ALL : patterns.get();
        if (shown == null) {
            message.set("");
            busy.set(false);
            return;
        }
        busy.set(true);
        message.set("computing the PCA of the " + choice.label() + " patterns");
        Dataset data = shown.dataset();
        background.execute(() -> {
            Pca result = null;
            String error = null;
            try {
                PatternSet set = choice.of(data);
                if (set.size() < 2) {
                    error = "the " + choice.label() + " patterns number " + set.size() + "; PCA needs at least 2";
                } else {
                    result = Pca.of(set);
                }
            } catch (RuntimeException e) {
                error = ErrorMessages.of(e);
            }
            Pca done = result;
            String failed = error;
            ui.execute(() -> show(id, done, failed));
        });
    }

    private void show(long id, Pca result, String error) {
        if (id != request) {
            return;
        }
        busy.set(false);
        if (result == null) {
            message.set(error);
            return;
        }
        message.set("");
        pca.set(result);
        List<PcaRow> rows = new ArrayList<>(4);
        for (int i = 0; i < 4; i++) {
            rows.add(PcaRow.of(result, i));
        }
        components.setAll(rows);
        summary.set(String.format(Locale.ROOT, "%d patterns; variance of the contributions %.4f (population variance"
                + " %.4f); mean input (%+.6f, %+.6f, %+.6f, %+.6f)", result.patterns(), result.contributionVariance(),
                result.contributionPopulationVariance(), result.mean()[0], result.mean()[1], result.mean()[2],
                result.mean()[3]));
    }

    /** Which patterns the PCA analyses (all by default). */
    public ObjectProperty<PatternChoice> patternsProperty() {
        return patterns;
    }

    /** Train, validation, test and all: patterns, invalid and excluded counts. */
    public ObservableList<SplitCounts> counts() {
        return countsView;
    }

    /** The four principal components, empty while computing or without a PCA. */
    public ObservableList<PcaRow> components() {
        return componentsView;
    }

    /** The PCA shown, null while computing, without a dataset, or for fewer than 2 patterns. */
    public ReadOnlyObjectProperty<Pca> pcaProperty() {
        return pca.getReadOnlyProperty();
    }

    public ReadOnlyStringProperty titleProperty() {
        return title.getReadOnlyProperty();
    }

    /** Patterns, the variances of the contributions and the mean input of the PCA shown. */
    public ReadOnlyStringProperty summaryProperty() {
        return summary.getReadOnlyProperty();
    }

    /** Progress or the one-line reason there is no PCA; empty when one is shown. */
    public ReadOnlyStringProperty messageProperty() {
        return message.getReadOnlyProperty();
    }

    /** Whether a PCA is being computed. */
    public ReadOnlyBooleanProperty busyProperty() {
        return busy.getReadOnlyProperty();
    }
}
