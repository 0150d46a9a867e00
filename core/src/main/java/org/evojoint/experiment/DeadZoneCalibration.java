package org.evojoint.experiment;

import java.util.Locale;
import java.util.Optional;

import org.evojoint.config.ConfigException;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.InvalidValueException;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * The dead zone of a run's network ({@code training.deadZone}, {@code docs/valid-poses.md}), calibrated after
 * training on the network's turns of valid patterns that the test split stays independent of.
 *
 * <p>By default those are {@link DeadZoneSpec#validPatterns()} valid patterns drawn for the purpose
 * ({@link #validSample}): the zone starts at a high percentile of the turns, and a percentile is only as good as
 * the number of patterns it rests on. The validation split holds the valid patterns the sampler happens to give,
 * a few hundred on a polygon and a handful on a small cone, where its 99.5th percentile is mostly noise. With
 * {@code validPatterns} 0 the zone is calibrated on the validation split's valid patterns instead, as before the
 * key.
 */
public final class DeadZoneCalibration {

    /**
     * The key of the calibration sample's seed among the streams of {@code dataset.seed}: the dataset's three splits
     * draw from the keys 0 to 2 ({@link DatasetGenerator}), so the sample is independent of all of them.
     */
    static final long SAMPLE_STREAM = 3;

    /**
     * The key of the check sample's seed ({@link #checkSample}): a fourth stream, independent of the splits and of
     * the calibration sample, so that a zone is measured on patterns it was not calibrated on.
     */
    static final long CHECK_STREAM = 4;

    /** The key of the sample's size. */
    private static final String SAMPLE_KEY = "training.deadZone.validPatterns";

    private DeadZoneCalibration() {
    }

    /**
     * Refuses, before any training, a configuration that asks for a dead zone it cannot calibrate: with
     * {@code validPatterns} 0, a validation split without valid patterns; otherwise a valid region the sampler
     * (almost) never hits, found by drawing the sample (deterministic, so the calibration after training draws the
     * same patterns again).
     */
    public static void check(RunConfig config, Dataset data) {
        if (config.training().deadZone().isEmpty()) {
            return;
        }
        DeadZoneSpec spec = config.training().deadZone().get();
        if (spec.drawsSample()) {
            validSample(config.joint(), config.dataset(), spec.validPatterns());
        } else if (data.validation().invalidCount() == data.validation().size()) {
            throw new ConfigException("training.deadZone", "needs valid patterns in the validation split to be"
                    + " calibrated on, and it has none (set dataset.invalidShare below 1, or a larger split, or"
                    + " training.deadZone.validPatterns above 0)");
        }
    }

    /** The zone for {@code net} as {@code config} asks, or {@link DeadZone#NONE} when it asks for none. */
    public static DeadZone of(RunConfig config, Network net, Dataset data) {
        if (config.training().deadZone().isEmpty()) {
            return DeadZone.NONE;
        }
        DeadZoneSpec spec = config.training().deadZone().get();
        return of(spec, config, net, calibrationSet(spec, config, data));
    }

    /**
     * Where the {@linkplain DeadZone#TAIL_CAP tail cap} bound on the zone {@link #of(RunConfig, Network, Dataset)}
     * gives {@code net} ({@link DeadZone#tail}); empty when {@code config} asks for no zone or the cap did not bind.
     * A run's report says it: the network is wrong on part of the valid region, which no zone mends.
     */
    public static Optional<DeadZone.Tail> tail(RunConfig config, Network net, Dataset data) {
        if (config.training().deadZone().isEmpty()) {
            return Optional.empty();
        }
        DeadZoneSpec spec = config.training().deadZone().get();
        double[] valid = validTurns(config, net, calibrationSet(spec, config, data));
        return DeadZone.tail(valid, spec.percentile(), calibrate(spec, valid));
    }

    /** The valid patterns {@code spec} calibrates on: its own sample, or the validation split's. */
    private static PatternSet calibrationSet(DeadZoneSpec spec, RunConfig config, Dataset data) {
        return spec.drawsSample() ? validSample(config.joint(), config.dataset(), spec.validPatterns())
                : data.validation();
    }

    /** The zone calibrated by {@code spec}'s percentile and ratio on the valid patterns of {@code set}. */
    public static DeadZone of(DeadZoneSpec spec, RunConfig config, Network net, PatternSet set) {
        return calibrate(spec, validTurns(config, net, set));
    }

    /** The zone {@code spec} calibrates on the turns {@code valid}, its refusals named after the key. */
    private static DeadZone calibrate(DeadZoneSpec spec, double[] valid) {
        try {
            return DeadZone.calibrate(valid, spec.percentile(), spec.ratio());
        } catch (IllegalArgumentException e) {
            throw new ConfigException("training.deadZone", e.getMessage());
        }
    }

    /** The turns of {@code net}'s valid patterns of {@code set}, fed and applied as {@code config} says. */
    private static double[] validTurns(RunConfig config, Network net, PatternSet set) {
        return validTurns(net, config.dataset().target(), config.dataset().targetHemisphere(),
                config.dataset().inputMode(), config.limbAxis(), set);
    }

    /**
     * The zone calibrated on the valid patterns of {@code set} for the network of {@code net}, applied as the file
     * says without any zone it has ({@link DeadZone#calibrate}, whose refusals it throws).
     */
    public static DeadZone of(NetFile net, PatternSet set, double percentile, double ratio) {
        return DeadZone.calibrate(validTurns(net, set), percentile, ratio);
    }

    /**
     * The turns in radians of the network of {@code net}, applied as the file says without any zone it has, of the
     * valid patterns of {@code set}: what {@link #of(NetFile, PatternSet, double, double)} calibrates on.
     */
    public static double[] validTurns(NetFile net, PatternSet set) {
        return validTurns(net.network(), net.target(), net.targetHemisphere(), net.inputMode(), net.limbAxis(), set);
    }

    /**
     * {@code count} valid patterns for {@code joint}, drawn as {@code dataset} draws its validation split (the same
     * sampler, hemisphere, target, target hemisphere and input mode) but with valid patterns only, by the
     * generator's rejection sampling, from {@link #sampleSeed}: the same patterns for the same {@code dataset.seed}
     * whatever the thread count, independent of the dataset's splits. A valid region too rarely hit for the
     * generator's budget of draws (about one valid draw in 2000) is refused in one line, at the generator's first
     * feasibility probe when it is never hit.
     *
     * @throws ConfigException naming {@code training.deadZone.validPatterns}
     */
    public static PatternSet validSample(Joint joint, DatasetSpec dataset, int count) {
        try {
            return validSample(joint, dataset, count, SAMPLE_KEY,
                    "lower it, or set it to 0 to calibrate on the validation split's valid patterns");
        } catch (InvalidValueException e) {
            throw ConfigException.of(e);
        }
    }

    /**
     * {@link #validSample(Joint, DatasetSpec, int)}, its refusal naming {@code key} (the setting that asked for
     * {@code count}) and ending with {@code fix}, what to do instead.
     *
     * @throws InvalidValueException naming {@code key}
     */
    public static PatternSet validSample(Joint joint, DatasetSpec dataset, int count, String key, String fix) {
        try {
            return DatasetGenerator.generate(joint, validOnly(dataset, count, sampleSeed(dataset.seed()))).train();
        } catch (DatasetGenerator.BalancingException e) {
            throw new InvalidValueException(key, String.format(Locale.ROOT, "cannot draw %d valid patterns to"
                    + " calibrate the dead zone on: only %.4f%% of the sampler's draws are valid; %s", count,
                    100 * e.share(), fix));
        }
    }

    /**
     * {@code count} valid patterns for {@code joint}, drawn as {@link #validSample} draws them but from a stream of
     * their own ({@link #CHECK_STREAM}): independent of the dataset's splits and of the calibration sample, to
     * measure how a zone treats valid poses on orientations it was not calibrated on. A test split holds only the
     * valid patterns the sampler happens to give (a few hundred on a polygon, a handful on a small cone), so a share
     * of 99 % measured on it is uncertain by about half a percent; on 10,000 patterns, by a tenth of that. Empty
     * when the valid region is too rarely hit for the generator's budget of draws.
     */
    public static PatternSet checkSample(Joint joint, DatasetSpec dataset, int count) {
        long seed = Rng.stream(dataset.seed(), CHECK_STREAM).nextLong() >>> 1;
        try {
            return DatasetGenerator.generate(joint, validOnly(dataset, count, seed)).train();
        } catch (DatasetGenerator.BalancingException e) {
            return PatternSet.empty();
        }
    }

    /** {@code dataset} drawing {@code count} training patterns, all valid, from {@code seed}, and nothing else. */
    private static DatasetSpec validOnly(DatasetSpec dataset, int count, long seed) {
        return dataset.toBuilder().splits(count, 0, 0).invalidShare(0).noBoundaryFocus().seed(seed).build();
    }

    /**
     * The seed of the calibration sample of a dataset seeded by {@code datasetSeed}: a stream of its own
     * ({@link #SAMPLE_STREAM}), non-negative as the sweeps' derived seeds are.
     */
    public static long sampleSeed(long datasetSeed) {
        return Rng.stream(datasetSeed, SAMPLE_STREAM).nextLong() >>> 1;
    }

    /** The turns in radians of the network's correction of the valid patterns of {@code set}, without a zone. */
    private static double[] validTurns(Network net, TargetKind target, TargetHemisphere hemisphere, InputMode mode,
                                       Vec3 limbAxis, PatternSet set) {
        double[][] fed = mode.fedInputs(set, target, hemisphere, limbAxis);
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
