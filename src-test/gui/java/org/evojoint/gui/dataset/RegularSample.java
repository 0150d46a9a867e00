package org.evojoint.gui.dataset;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.gui.fx.SampleFiles;
import org.evojoint.gui.shown.ShownDataset;

/** The dataset of samples/regular-cone-20.json, generated once by core as {@code evojoint dataset} generates it. */
final class RegularSample {

    private static ShownDataset shown;

    private RegularSample() {
    }

    static synchronized ShownDataset dataset() {
        if (shown == null) {
            RunConfig c = ConfigReader.read(SampleFiles.file("regular-cone-20.json"));
            shown = new ShownDataset(DatasetGenerator.generate(c.joint(), c.dataset()), c.joint(),
                    "regular-cone-20.json");
        }
        return shown;
    }
}
