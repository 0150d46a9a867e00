package org.evojoint.gui.run;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;

/** Runs small enough for a unit test: the paper's regular cone, 4 individuals, at most 3 hidden nodes, 8 epochs. */
public final class TinyConfigs {

    private TinyConfigs() {
    }

    public static RunConfig generations(int generations) {
        return ConfigReader.parse(json(generations));
    }

    /** The configuration file of {@link #generations}. */
    public static String json(int generations) {
        return json(generations, 60, 8);
    }

    /**
     * A run whose generations last long enough (a second or so) for a view test to click Pause or Stop while one
     * is being evaluated.
     */
    public static String slowJson(int generations) {
        return json(generations, 300, 4000);
    }

    private static String json(int generations, int train, int maxEpochs) {
        return "{\"name\": \"tiny-gui\","
                + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": " + train + ", \"validation\": 30, \"test\": 30, \"seed\": 5},"
                + " \"evolution\": {\"maxHidden\": 3, \"population\": 4, \"generations\": " + generations
                + ", \"seed\": 11}, \"training\": {\"maxEpochs\": " + maxEpochs + "}}";
    }
}
