package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.io.InvalidValueException;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code evojoint calibrate NET.json --out NEW.json}: the net with a smooth dead zone calibrated on the turns of
 * valid patterns ({@link DeadZone#calibrate}): by default those {@code "deadZone": {}} draws in a run, from the
 * configuration in the net's provenance ({@link DeadZoneCalibration#validSample}), so that the zone of a run's net
 * is reproduced exactly; with {@code --data FILE.csv}, the valid patterns of that file's validation split.
 */
@Command(name = "calibrate", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Write a copy of a network file with a smooth dead zone (io.deadZone, net format version 4):"
                + " corrections that turn by less than the zone's start are the identity, those above its end are"
                + " unchanged, and a smooth ramp joins them. The start is a percentile of the network's turns of"
                + " valid patterns, but at most 4 times their 90th percentile, and the end a multiple of it. The"
                + " valid patterns are by default drawn for it from the configuration in the net's provenance, as"
                + " training.deadZone draws them in a run; with --data, those of the file's validation split (see"
                + " docs/valid-poses.md).")
final class CalibrateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NET.json", description = "Network file (see docs/net-format.md).")
    Path net;

    @Option(names = {"-d", "--data"}, paramLabel = "FILE.csv",
            description = "Dataset file written by 'evojoint dataset': calibrate on its validation split's valid"
                    + " patterns instead of a sample drawn from the net's provenance.")
    Path data;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "NEW.json", description = "The calibrated net.")
    Path out;

    @Option(names = {"-f", "--force"}, description = "Replace NEW.json if it exists.")
    boolean force;

    @Option(names = "--percentile", paramLabel = "P", defaultValue = "99.5",
            description = "Percentile of the valid patterns' turns where the zone starts (default: ${DEFAULT-VALUE}).")
    double percentile;

    @Option(names = "--ratio", paramLabel = "R", defaultValue = "2",
            description = "The zone's end as a multiple of its start, above 1 (default: ${DEFAULT-VALUE}).")
    double ratio;

    @Option(names = "--valid-patterns", paramLabel = "N",
            description = "How many valid patterns to draw from the configuration in the net's provenance, as"
                    + " training.deadZone.validPatterns does (default: " + DeadZoneSpec.DEFAULT_VALID_PATTERNS
                    + "); 0 calibrates on the validation split of --data instead.")
    Integer validPatterns;

    @Override
    public Integer call() {
        if (!(percentile >= 0 && percentile <= 100)) {
            throw new CliException(ExitCodes.USAGE, "--percentile must be in [0, 100], got " + percentile);
        }
        if (!(ratio > 1) || !Double.isFinite(ratio)) {
            throw new CliException(ExitCodes.USAGE, "--ratio must be above 1, got " + ratio);
        }
        int sample = validPatterns == null ? (data == null ? DeadZoneSpec.DEFAULT_VALID_PATTERNS : 0) : validPatterns;
        if (sample < 0 || sample > DeadZoneSpec.MAX_VALID_PATTERNS) {
            throw new CliException(ExitCodes.USAGE, "--valid-patterns must be an integer in [0, "
                    + DeadZoneSpec.MAX_VALID_PATTERNS + "], got " + sample);
        }
        if (sample > 0 && data != null) {
            throw new CliException(ExitCodes.USAGE, "--valid-patterns " + sample + " draws its own valid patterns"
                    + " and --data calibrates on the file's validation split: give one of them");
        }
        if (sample == 0 && data == null) {
            throw new CliException(ExitCodes.USAGE, "--valid-patterns 0 calibrates on a dataset's validation split:"
                    + " give it with --data FILE.csv");
        }
        NetFile nf = NetFile.read(net).withDeadZone(DeadZone.NONE);
        Outputs.checkFile(out, force);
        ObjectNode prov = nf.provenance();
        ObjectNode cal = prov.putObject("deadZoneCalibration");
        PatternSet set;
        String source;
        if (sample > 0) {
            RunConfig config = provenanceConfig(nf);
            try {
                set = DeadZoneCalibration.validSample(nf.joint(), config.dataset(), sample, "--valid-patterns",
                        "draw fewer, or calibrate on a dataset's validation split with --data FILE.csv");
            } catch (InvalidValueException e) {
                throw new CliException(ExitCodes.BAD_INPUT, net + ": " + e.getMessage());
            }
            long seed = config.dataset().seed();
            cal.put("drawnFrom", "provenance.config");
            cal.put("datasetSeed", seed);
            cal.put("sampleSeed", DeadZoneCalibration.sampleSeed(seed));
            source = String.format(Locale.ROOT, "%d valid patterns drawn from the net's configuration (dataset.seed"
                    + " %d)", sample, seed);
        } else {
            set = DatasetCsv.read(data).split(Split.VALIDATION);
            if (set.size() == set.invalidCount()) {
                throw new CliException(ExitCodes.BAD_INPUT, data + ": its validation split has no valid patterns to"
                        + " calibrate a dead zone on");
            }
            cal.put("data", data.toString());
            cal.put("split", Split.VALIDATION.label());
            int valid = set.size() - set.invalidCount();
            source = valid + (valid == 1 ? " valid validation pattern" : " valid validation patterns");
        }
        DeadZone zone;
        double[] turns = DeadZoneCalibration.validTurns(nf, set);
        try {
            zone = DeadZone.calibrate(turns, percentile, ratio);
        } catch (IllegalArgumentException e) {
            throw new CliException(ExitCodes.BAD_INPUT, (data != null ? data : net) + ": " + e.getMessage());
        }
        cal.put("validPatterns", set.size() - set.invalidCount());
        cal.put("percentile", percentile);
        cal.put("ratio", ratio);
        cal.put("tailCap", DeadZone.TAIL_CAP);
        NetFile calibrated = new NetFile(nf.network(), nf.target(), nf.targetHemisphere(), nf.inputMode(),
                nf.limbAxis(), nf.constraint(), prov, zone);
        calibrated.write(out);
        PrintWriter w = spec.commandLine().getOut();
        w.printf(Locale.ROOT, "dead zone %s to %s deg (the %s-th percentile of the turns of %s or %s times their"
                + " 90th, whichever is lower; times %s)%n", zone.startDeg(), zone.endDeg(), EvalReport.plain(percentile),
                source, EvalReport.plain(DeadZone.TAIL_CAP), EvalReport.plain(ratio));
        DeadZone.tail(turns, percentile, zone).ifPresent(t -> RunReport.tail(w, percentile, t));
        w.printf(Locale.ROOT, "wrote %s%n", out);
        return ExitCodes.OK;
    }

    /** The run configuration in {@code nf}'s provenance, which the valid patterns are drawn from. */
    private RunConfig provenanceConfig(NetFile nf) {
        JsonNode config = nf.provenance().get("config");
        String fix = "; calibrate on a dataset's validation split with --data FILE.csv";
        if (config == null || !config.isObject()) {
            throw new CliException(ExitCodes.BAD_INPUT, net + ": its provenance holds no configuration to draw"
                    + " valid patterns from" + fix);
        }
        try {
            return ConfigReader.fromJson(config);
        } catch (IllegalArgumentException e) { // ConfigException included
            throw new CliException(ExitCodes.BAD_INPUT, net + ": its provenance configuration cannot be read ("
                    + e.getMessage() + ")" + fix);
        }
    }
}
