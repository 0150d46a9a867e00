package org.evojoint.experiment;

import org.evojoint.config.ConfigException;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.PatternSet;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.Network;

/**
 * The dead zone of a run's network ({@code training.deadZone}, {@code docs/valid-poses.md}): calibrated after
 * training on the turns of the validation split's valid patterns, the split that chose the network and that the
 * test split stays independent of.
 */
public final class DeadZoneCalibration {

    private DeadZoneCalibration() {
    }

    /**
     * Refuses, before any training, a configuration that asks for a dead zone whose validation split has no valid
     * pattern to calibrate it on.
     */
    public static void check(RunConfig config, Dataset data) {
        if (config.training().deadZone().isPresent() && data.validation().invalidCount() == data.validation().size()) {
            throw new ConfigException("training.deadZone", "needs valid patterns in the validation split to be"
                    + " calibrated on, and it has none (set dataset.invalidShare below 1, or a larger split)");
        }
    }

    /** The zone for {@code net} as {@code config} asks, or {@link DeadZone#NONE} when it asks for none. */
    public static DeadZone of(RunConfig config, Network net, Dataset data) {
        if (config.training().deadZone().isEmpty()) {
            return DeadZone.NONE;
        }
        return of(config.training().deadZone().get(), config, net, data.validation());
    }

    /** The zone calibrated by {@code spec} on the valid patterns of {@code validation}. */
    public static DeadZone of(DeadZoneSpec spec, RunConfig config, Network net, PatternSet validation) {
        double[][] fed = config.dataset().inputMode().trainingSet(validation, config.dataset().target(),
                config.dataset().targetHemisphere(), config.limbAxis()).inputs();
        double[] turns = Metrics.turns(validation, net.forward(fed, validation.size()), config.dataset().target(),
                config.dataset().inputMode(), config.limbAxis(), DeadZone.NONE);
        int n = validation.size() - validation.invalidCount();
        double[] valid = new double[n];
        for (int i = 0, k = 0; i < validation.size(); i++) {
            if (validation.valid(i)) {
                valid[k++] = turns[i];
            }
        }
        try {
            return DeadZone.calibrate(valid, spec.percentile(), spec.ratio());
        } catch (IllegalArgumentException e) {
            throw new ConfigException("training.deadZone", e.getMessage());
        }
    }
}
