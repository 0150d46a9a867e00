package org.evojoint.gui.app;

import java.nio.file.Path;
import java.time.Clock;
import java.time.Instant;
import java.time.ZoneOffset;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.workspace.Workspace;

/** The window's model over a same-thread workspace, the project's samples and a tiny run. */
final class AppFixtures {

    /** 2026-12-14 21:30:05 UTC, for the default run directory. */
    static final Clock CLOCK = Clock.fixed(Instant.parse("2026-12-14T21:30:05Z"), ZoneOffset.UTC);

    private AppFixtures() {
    }

    static MainViewModel model(Path dir, Dialogs dialogs) {
        return model(new Workspace(UiThread.sameThread(), Background.inline()), dir, dialogs);
    }

    static MainViewModel model(Workspace ws, Path dir, Dialogs dialogs) {
        return new MainViewModel(ws, dialogs, new RecentFiles(dir.resolve("config/recent.json")), dir, CLOCK, 0);
    }

    /** The project's samples directory (the tests run in gui/). */
    static Path samples() {
        return Samples.projectDirectory().orElseThrow().resolve("samples");
    }

    static Path sample(String name) {
        return samples().resolve(name);
    }

    /** The paper's regular cone, 4 individuals, at most 3 hidden nodes, 8 epochs: a run of a second. */
    static RunConfig tiny(int generations) {
        return ConfigReader.parse("{\"name\": \"tiny-app\","
                + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30, \"seed\": 5},"
                + " \"evolution\": {\"maxHidden\": 3, \"population\": 4, \"generations\": " + generations
                + ", \"seed\": 11}, \"training\": {\"maxEpochs\": 8}}");
    }
}
