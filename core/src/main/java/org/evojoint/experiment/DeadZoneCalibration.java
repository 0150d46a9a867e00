package org.evojoint.experiment;

import org.evojoint.config.ConfigException;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;
import org.evojoint.quaternion.Vec3;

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
        double[] valid = validTurns(net, config.dataset().target(), config.dataset().targetHemisphere(),
                config.dataset().inputMode(), config.limbAxis(), validation);
        try {
            return DeadZone.calibrate(valid, spec.percentile(), spec.ratio());
        } catch (IllegalArgumentException e) {
            throw new ConfigException("training.deadZone", e.getMessage());
        }
    }

    /**
     * The zone calibrated on the valid patterns of {@code validation} for the network of {@code net}, applied as
     * the file says without any zone it has ({@link DeadZone#calibrate}, whose refusals it throws).
     */
    public static DeadZone of(NetFile net, PatternSet validation, double percentile, double ratio) {
        return DeadZone.calibrate(validTurns(net.network(), net.target(), net.targetHemisphere(), net.inputMode(),
                net.limbAxis(), validation), percentile, ratio);
    }

    /** The turns in radians of the network's correction of the valid patterns of {@code set}, without a zone. */
    private static double[] validTurns(Network net, TargetKind target, TargetHemisphere hemisphere, InputMode mode,
                                       Vec3 limbAxis, PatternSet set) {
        double[][] fed = mode.trainingSet(set, target, hemisphere, limbAxis).inputs();
        double[] turns = Metrics.turns(set, net.forward(fed, set.size()), target, mode, limbAxis, DeadZone.NONE);
        double[] valid = new double[set.size() - set.invalidCount()];
        for (int i = 0, k = 0; i < set.size(); i++) {
            if (set.valid(i)) {
                valid[k++] = turns[i];
            }
        }
        return valid;
    }
}
