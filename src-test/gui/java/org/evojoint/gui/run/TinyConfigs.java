package org.evojoint.gui.run;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;

/** Runs small enough for a unit test: the paper's regular cone, 4 individuals, at most 3 hidden nodes, 8 epochs. */
final class TinyConfigs {

    private TinyConfigs() {
    }

    static RunConfig generations(int generations) {
        return ConfigReader.parse("{\"name\": \"tiny-gui\","
                + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30, \"seed\": 5},"
                + " \"evolution\": {\"maxHidden\": 3, \"population\": 4, \"generations\": " + generations
                + ", \"seed\": 11}, \"training\": {\"maxEpochs\": 8}}");
    }
}
