package org.evojoint.config;

import static org.evojoint.io.Checks.intIn;
import static org.evojoint.io.Checks.numberIn;

/**
 * The {@code training.deadZone} key: how a trained network's smooth dead zone is calibrated
 * ({@code docs/valid-poses.md}). The zone starts at the {@code percentile}-th percentile of the network's turns of
 * valid patterns and ends at {@code ratio} times that. The valid patterns are {@code validPatterns} drawn for the
 * purpose from the run's own dataset settings ({@code org.evojoint.experiment.DeadZoneCalibration}), or, when it
 * is 0, the validation split's. Immutable; the values validate themselves.
 *
 * @param percentile    in [50, 100]: the share of the valid patterns left exactly alone
 * @param ratio         the zone's end over its start, in (1, 100]
 * @param validPatterns in [0, {@link #MAX_VALID_PATTERNS}]: how many valid patterns to draw to calibrate on; 0
 *                      calibrates on the validation split's valid patterns instead
 */
public record DeadZoneSpec(double percentile, double ratio, int validPatterns) {

    /**
     * The default sample: enough valid patterns that the 99.5th percentile rests on 10 above it (a split of a few
     * hundred has one or two), drawn in well under a second even where 1 % of the sampler's draws are valid.
     */
    public static final int DEFAULT_VALID_PATTERNS = 2000;

    /** The largest sample accepted, to catch typos before they take minutes of rejection sampling. */
    public static final int MAX_VALID_PATTERNS = 1_000_000;

    /**
     * The calibration {@code {"deadZone": {}}} means: the 99.5th percentile of the turns of 2000 valid patterns
     * drawn for it, an end twice the start.
     */
    public static final DeadZoneSpec DEFAULT = new DeadZoneSpec(99.5, 2, DEFAULT_VALID_PATTERNS);

    public DeadZoneSpec {
        numberIn("training.deadZone.percentile", percentile, 50, 100);
        numberIn("training.deadZone.ratio", ratio, 1, 100, false, true);
        intIn("training.deadZone.validPatterns", validPatterns, 0, MAX_VALID_PATTERNS);
    }

    /** Calibrated on the default sample of {@link #DEFAULT_VALID_PATTERNS} valid patterns. */
    public DeadZoneSpec(double percentile, double ratio) {
        this(percentile, ratio, DEFAULT_VALID_PATTERNS);
    }

    /** Whether the zone is calibrated on a sample drawn for it rather than on the validation split. */
    public boolean drawsSample() {
        return validPatterns > 0;
    }
}
