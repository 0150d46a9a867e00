package org.evojoint.gui.workspace;

import java.nio.file.Path;

import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleObjectProperty;

import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.shown.ShownMember;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.config.RunConfig;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.run.RunViewModel;
import org.evojoint.gui.setup.SetupViewModel;

/**
 * What the window's views share, without the toolkit: the configuration being edited, the run being watched,
 * and the network and dataset that the 3D, dataset, track and export views show. Views read and set these
 * properties on the UI thread; long work goes to {@link #background()} and comes back through {@link #ui()}.
 */
public final class Workspace {

    private final UiThread ui;
    private final Background background;
    private final SetupViewModel setup;
    private final RunViewModel run;
    private final ObjectProperty<ShownNet> net = new SimpleObjectProperty<>(this, "net");
    private final ObjectProperty<ShownDataset> dataset = new SimpleObjectProperty<>(this, "dataset");
    private final ObjectProperty<ShownMember> member = new SimpleObjectProperty<>(this, "member");
    private final ObjectProperty<Path> runDirectory = new SimpleObjectProperty<>(this, "runDirectory");
    private final IntegerProperty threads = new SimpleIntegerProperty(this, "threads",
            Math.max(1, Runtime.getRuntime().availableProcessors()));

    /** A workspace whose models post to {@code ui} and work on {@code background}. */
    public Workspace(UiThread ui, Background background) {
        if (ui == null || background == null) {
            throw new IllegalArgumentException("a workspace needs a UI thread and a background executor");
        }
        this.ui = ui;
        this.background = background;
        this.setup = new SetupViewModel();
        this.run = new RunViewModel(ui, background);
    }

    public UiThread ui() {
        return ui;
    }

    public Background background() {
        return background;
    }

    /** The configuration being edited. */
    public SetupViewModel setup() {
        return setup;
    }

    /** The evolution being run or watched. */
    public RunViewModel run() {
        return run;
    }

    /** The network shown in the 3D view and exported by File, Export net; null when there is none yet. */
    public ObjectProperty<ShownNet> netProperty() {
        return net;
    }

    /** The dataset shown in the 3D and dataset views; null when there is none yet. */
    public ObjectProperty<ShownDataset> datasetProperty() {
        return dataset;
    }

    /** The individual selected in the run's population; null when none is. */
    public ObjectProperty<ShownMember> memberProperty() {
        return member;
    }

    /** Where the next run started here is written (a new or empty directory, as for {@code evojoint evolve}). */
    public ObjectProperty<Path> runDirectoryProperty() {
        return runDirectory;
    }

    /** The worker threads of the next run started here (results do not depend on it). */
    public IntegerProperty threadsProperty() {
        return threads;
    }

    /**
     * Starts an evolution of the configuration being edited in {@link #runDirectoryProperty()} with
     * {@link #threadsProperty()} threads.
     *
     * @return false, starting nothing, when the configuration is invalid, no directory is set, the thread count is
     *         below 1 or a run is active
     */
    public boolean startRun() {
        Path dir = runDirectory.get();
        if (dir == null || threads.get() < 1 || !run.canStartProperty().get()) {
            return false;
        }
        RunConfig config = setup.config().orElse(null);
        return config != null && run.start(config, dir, threads.get());
    }
}
