package org.evojoint.gui.app;

import org.evojoint.gui.dataset.DatasetPane;
import org.evojoint.gui.genome.GenomeView;
import org.evojoint.gui.limb.Limb3DView;
import org.evojoint.gui.run.view.RunPane;
import org.evojoint.gui.setup.view.SetupPane;
import org.evojoint.gui.track.TrackPane;
import org.evojoint.gui.workspace.Workspace;

/**
 * The application's views, one tab each, in the order of a session: set up, run, inspect the genome, look at the
 * corrections in 3D, the dataset, a track.
 */
record Views(SetupPane setup, RunPane run, GenomeView genome, Limb3DView limb, DatasetPane dataset,
             TrackPane track) {

    /** Adds every view to {@code window} over its workspace. */
    static Views install(MainWindow window) {
        Workspace ws = window.workspace();
        Views v = new Views(new SetupPane(ws), new RunPane(ws), new GenomeView(ws), new Limb3DView(ws),
                new DatasetPane(ws), new TrackPane(ws));
        window.addView("Setup", "setup", v.setup.node());
        window.addPendingEditCommitter(v.setup::commitPendingEdit);
        v.run.setRunOpener(window.model()::openRunDirectory);
        window.addView("Run", "run", v.run.node());
        window.addView("Genome and network", "genome", v.genome.node());
        window.addView("3D limb", "limb", v.limb.node());
        window.addView("Dataset", "dataset", v.dataset.node());
        window.addView("Track", "track", v.track.node());
        return v;
    }
}
