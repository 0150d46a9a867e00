package org.evojoint.report;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigException;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.correction.BoundaryJump;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.PatternSet;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.metrics.ValidTurns;
import org.evojoint.netfile.NetFile;

/**
 * How one run's best network treats valid poses, without and with a dead zone (issue 9's fourth deliverable,
 * docs/valid-poses.md): the share of valid orientations turned by less than {@link ValidTurns#SMALL_DEG}, on a
 * check sample of {@link #CHECK_PATTERNS} valid patterns drawn for it ({@link DeadZoneCalibration#checkSample}:
 * from the run's dataset settings, independent of its splits and of the zone's calibration sample), and the mean
 * endpoint error of the test split's invalid patterns, for the network without any zone and with one; and the
 * largest change of the corrected orientation across the boundary with the zone, beside the exact correction's. The zone is the net's own when its file has one, else one calibrated here as
 * {@code "deadZone": {}} would calibrate it during the run ({@link DeadZoneSpec#DEFAULT}: on its sample of valid
 * patterns drawn from the run's dataset settings, {@link DeadZoneCalibration#validSample}), so that a sweep run
 * without zones shows what they would do. Immutable.
 *
 * @param validCheck       the check sample's valid patterns, which the shares are of ({@link #CHECK_PATTERNS}, or
 *                         0 where the sampler hits the valid region too rarely to draw them)
 * @param validCalibration the valid patterns the zone was calibrated on: a zone calibrated here, its sample's
 *                         (0 when none could be drawn); the net's own, those its provenance or its run's
 *                         {@code training.deadZone} says (the sample's size, or the validation split's valid
 *                         patterns for {@code validPatterns} 0 or a net that does not say)
 * @param zoneCalibrated   whether the zone was calibrated here (the net had none)
 * @param zone             the zone ({@link DeadZone#NONE} when no valid pattern could be drawn to calibrate one on)
 * @param shareWithout     the check sample's share of valid orientations turned by less than 0.25 degree, no zone
 *                         ({@code NaN} when it could not be drawn)
 * @param shareWith        the same with the zone
 * @param invalidWithout   the test split's mean endpoint error of the invalid patterns, no zone ({@code NaN} when
 *                         it has none)
 * @param invalidWith      the same with the zone
 * @param jumpNetDeg       the largest change of the corrected orientation across the boundary, degrees, network
 *                         with the zone ({@link BoundaryJump}, its default draws, distance and seed 1)
 * @param jumpExactDeg     the same for the exact correction
 */
public record ValidPoses(int validCheck, int validCalibration, boolean zoneCalibrated, DeadZone zone,
                         double shareWithout, double shareWith, double invalidWithout, double invalidWith,
                         double jumpNetDeg, double jumpExactDeg) {

    /** The seed of the boundary-jump directions: fixed, so that every run is measured on the same pairs. */
    static final long JUMP_SEED = 1;

    /**
     * The size of the check sample: a share of 99 % measured on it has a sampling error of 0.1 % (on a test split's
     * few hundred valid patterns, of 0.5 %: a run that leaves 99.5 % alone could show 98.9 %).
     */
    public static final int CHECK_PATTERNS = 10_000;

    /** The figures of {@code cell}'s best network on {@code data}, the cell's dataset. */
    public static ValidPoses of(CellResult cell, Dataset data) {
        NetFile net = NetFile.read(cell.dir().resolve(EvolutionRun.BEST_NET));
        return of(net, cell.config(), data);
    }

    /**
     * The figures of {@code net} on the check sample of {@code config}, the net's run's configuration, and on the
     * test split of {@code data}, its dataset, calibrating a zone on the sample {@code "deadZone": {}} draws from
     * {@code config} when the net has none.
     */
    public static ValidPoses of(NetFile net, RunConfig config, Dataset data) {
        NetFile raw = net.withDeadZone(DeadZone.NONE);
        boolean calibrate = !net.deadZone().active();
        DeadZone zone = net.deadZone();
        int calibration;
        if (calibrate) {
            PatternSet sample = defaultSample(config);
            calibration = sample.size();
            zone = sample.size() == 0 ? DeadZone.NONE : DeadZoneCalibration.of(raw, sample,
                    DeadZoneSpec.DEFAULT.percentile(), DeadZoneSpec.DEFAULT.ratio());
        } else {
            calibration = ownCalibration(net, config, data.validation());
        }
        PatternSet test = data.test();
        double[][] out = raw.outputs(test);
        PatternSet check = DeadZoneCalibration.checkSample(config.joint(), config.dataset(), CHECK_PATTERNS);
        double[][] checkOut = check.size() == 0 ? null : raw.outputs(check);
        BoundaryJump jump = BoundaryJump.measure(new NetworkCorrector(raw.withDeadZone(zone)),
                BoundaryJump.DEFAULT_DRAWS, BoundaryJump.DEFAULT_DELTA_DEG, JUMP_SEED);
        return new ValidPoses(check.size(), calibration, calibrate, zone,
                share(raw, check, checkOut, DeadZone.NONE), share(raw, check, checkOut, zone),
                invalid(raw, test, out, DeadZone.NONE), invalid(raw, test, out, zone),
                jump.maxNetDeg(), jump.maxExactDeg());
    }

    /** The sample {@code "deadZone": {}} calibrates on in a run of {@code config}; empty when it cannot be drawn. */
    private static PatternSet defaultSample(RunConfig config) {
        try {
            return DeadZoneCalibration.validSample(config.joint(), config.dataset(),
                    DeadZoneSpec.DEFAULT.validPatterns());
        } catch (ConfigException e) { // a valid region the sampler (almost) never hits: no zone, as the run would
            return PatternSet.empty();
        }
    }

    /**
     * The valid patterns a net's own zone was calibrated on: those {@code evojoint calibrate} recorded in its
     * provenance, else those of its run's {@code training.deadZone}, else the validation split's.
     */
    private static int ownCalibration(NetFile net, RunConfig config, PatternSet validation) {
        JsonNode recorded = net.provenance().path("deadZoneCalibration").path("validPatterns");
        if (recorded.canConvertToInt()) {
            return recorded.intValue();
        }
        return config.training().deadZone().filter(DeadZoneSpec::drawsSample).map(DeadZoneSpec::validPatterns)
                .orElse(validation.size() - validation.invalidCount());
    }

    private static double share(NetFile n, PatternSet set, double[][] out, DeadZone zone) {
        if (set.invalidCount() == set.size()) { // no valid pattern (an empty check sample)
            return Double.NaN;
        }
        return ValidTurns.of(set, Metrics.turns(set, out, n.target(), n.inputMode(), n.limbAxis(), zone)).shareBelow();
    }

    private static double invalid(NetFile n, PatternSet set, double[][] out, DeadZone zone) {
        if (set.invalidCount() == 0) {
            return Double.NaN;
        }
        return Metrics.evaluateClass(set, out, false, n.target(), n.targetHemisphere(), n.inputMode(), n.limbAxis(),
                Metrics.DEFAULT_THRESHOLD_DEG, zone).meanPythagorean();
    }

    /** The invalid patterns' error with the zone relative to without it, minus one: 0.05 is 5 % worse. */
    public double invalidChange() {
        return invalidWith / invalidWithout - 1;
    }
}
