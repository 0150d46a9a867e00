package org.evojoint.config;

import static org.evojoint.io.Checks.numberIn;

/**
 * The {@code training.deadZone} key: how a trained network's smooth dead zone is calibrated on the validation
 * split ({@code docs/valid-poses.md}). The zone starts at the {@code percentile}-th percentile of the turns of the
 * split's valid patterns and ends at {@code ratio} times that. Immutable; the values validate themselves.
 *
 * @param percentile in [50, 100]: the share of the validation split's valid patterns left exactly alone
 * @param ratio      the zone's end over its start, in (1, 100]
 */
public record DeadZoneSpec(double percentile, double ratio) {

    /** The calibration {@code {"deadZone": {}}} means: the 99.5th percentile, an end twice the start. */
    public static final DeadZoneSpec DEFAULT = new DeadZoneSpec(99.5, 2);

    public DeadZoneSpec {
        numberIn("training.deadZone.percentile", percentile, 50, 100);
        numberIn("training.deadZone.ratio", ratio, 1, 100, false, true);
    }
}
