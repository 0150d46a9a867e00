package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code evojoint calibrate NET.json --data FILE.csv --out NEW.json}: the net with a smooth dead zone calibrated on
 * the turns of the validation split's valid patterns ({@link DeadZone#calibrate}).
 */
@Command(name = "calibrate", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Write a copy of a network file with a smooth dead zone (io.deadZone, net format version 4):"
                + " corrections that turn by less than the zone's start are the identity, those above its end are"
                + " unchanged, and a smooth ramp joins them. The start is a percentile of the turns of the"
                + " validation split's valid patterns, the end a multiple of it (see docs/valid-poses.md).")
final class CalibrateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NET.json", description = "Network file (see docs/net-format.md).")
    Path net;

    @Option(names = {"-d", "--data"}, required = true, paramLabel = "FILE.csv",
            description = "Dataset file written by 'evojoint dataset'; its validation split is used.")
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

    @Override
    public Integer call() {
        if (!(percentile >= 0 && percentile <= 100)) {
            throw new CliException(ExitCodes.USAGE, "--percentile must be in [0, 100], got " + percentile);
        }
        if (!(ratio > 1) || !Double.isFinite(ratio)) {
            throw new CliException(ExitCodes.USAGE, "--ratio must be above 1, got " + ratio);
        }
        NetFile nf = NetFile.read(net).withDeadZone(DeadZone.NONE);
        Outputs.checkFile(out, force);
        PatternSet set = DatasetCsv.read(data).split(Split.VALIDATION);
        int valid = set.size() - set.invalidCount();
        if (valid == 0) {
            throw new CliException(ExitCodes.BAD_INPUT, data + ": its validation split has no valid patterns to"
                    + " calibrate a dead zone on");
        }
        DeadZone zone;
        try {
            zone = DeadZoneCalibration.of(nf, set, percentile, ratio);
        } catch (IllegalArgumentException e) {
            throw new CliException(ExitCodes.BAD_INPUT, data + ": " + e.getMessage());
        }
        ObjectNode prov = nf.provenance();
        ObjectNode cal = prov.putObject("deadZoneCalibration");
        cal.put("data", data.toString());
        cal.put("split", Split.VALIDATION.label());
        cal.put("validPatterns", valid);
        cal.put("percentile", percentile);
        cal.put("ratio", ratio);
        NetFile calibrated = new NetFile(nf.network(), nf.target(), nf.targetHemisphere(), nf.inputMode(),
                nf.limbAxis(), nf.constraint(), prov, zone);
        calibrated.write(out);
        PrintWriter w = spec.commandLine().getOut();
        w.printf(Locale.ROOT, "dead zone %s to %s deg (the %s-th percentile of %d valid validation patterns' turns,"
                + " times %s)%nwrote %s%n", zone.startDeg(), zone.endDeg(), EvalReport.plain(percentile), valid,
                EvalReport.plain(ratio), out);
        return ExitCodes.OK;
    }
}
