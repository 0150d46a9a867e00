package org.evojoint.gui.workspace;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;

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
}
