package org.evojoint.gui.app;

import org.evojoint.gui.dataset.DatasetPane;
import org.evojoint.gui.genome.GenomeView;
import org.evojoint.gui.limb.Limb3DView;
import org.evojoint.gui.run.view.RunPane;
import org.evojoint.gui.setup.view.SetupPane;
import org.evojoint.gui.track.TrackPane;
import org.evojoint.gui.workspace.Workspace;

/** The application's views, one tab each, in the order of a session: set up, run, inspect. */
final class Views {

    private Views() {
    }

    /** Adds every view to {@code window} over its workspace. */
    static void install(MainWindow window) {
        Workspace ws = window.workspace();
        SetupPane setup = new SetupPane(ws);
        window.addView("Setup", "setup", setup.node());
        window.addPendingEditCommitter(setup::commitPendingEdit);
        RunPane run = new RunPane(ws);
        run.setRunOpener(window.model()::openRunDirectory);
        window.addView("Run", "run", run.node());
        window.addView("Genome and network", "genome", new GenomeView(ws).node());
        window.addView("3D limb", "limb", new Limb3DView(ws).node());
        window.addView("Dataset", "dataset", new DatasetPane(ws).node());
        window.addView("Track", "track", new TrackPane(ws).node());
    }
}
