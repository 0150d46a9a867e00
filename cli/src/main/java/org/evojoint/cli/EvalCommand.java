package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.Callable;

import org.evojoint.correction.BoundaryJump;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.correction.SteepPatterns;
import org.evojoint.correction.TrainingDomain;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.metrics.ValidTurns;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint eval NET.json --data FILE.csv}: a network's metrics on every non-empty split of a dataset. */
@Command(name = "eval", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Evaluate a network file on every non-empty split of a dataset CSV: SSE, MSE, Pythagorean and"
                + " angular errors, and the network as a validity classifier (see docs/datasets.md).")
final class EvalCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "NET.json", description = "Network file (see docs/net-format.md).")
    Path net;

    @Option(names = {"-d", "--data"}, required = true, paramLabel = "FILE.csv",
            description = "Dataset file written by 'evojoint dataset'.")
    Path data;

    @Option(names = {"-o", "--out"}, paramLabel = "OUT.csv",
            description = "Also write the raw network outputs, one row per pattern in file order.")
    Path out;

    @Option(names = {"-f", "--force"}, description = "Replace OUT.csv if it exists.")
    boolean force;

    @Option(names = "--threshold", paramLabel = "DEG", defaultValue = "" + Metrics.DEFAULT_THRESHOLD_DEG,
            description = "Turn in degrees above which the network counts as classifying a pattern invalid"
                    + " (default: ${DEFAULT-VALUE}).")
    double thresholdDeg;

    @Option(names = "--json", description = "Print the metrics as JSON, keyed by split.")
    boolean json;

    @Option(names = "--no-dead-zone", description = "Evaluate the network without the dead zone of its file"
            + " (io.deadZone, docs/valid-poses.md), as it was before calibration.")
    boolean noDeadZone;

    @Option(names = "--boundary-jump", description = "Also measure the largest and mean change of the corrected"
            + " orientation between neighbouring orientations across the constraint's boundary, for the network and"
            + " for the exact correction (docs/valid-poses.md).")
    boolean boundaryJump;

    @Option(names = "--jump-pairs", paramLabel = "N", defaultValue = "" + BoundaryJump.DEFAULT_DRAWS,
            description = "Directions drawn for --boundary-jump (default: ${DEFAULT-VALUE}).")
    int jumpDraws;

    @Option(names = "--jump-delta", paramLabel = "DEG", defaultValue = "" + BoundaryJump.DEFAULT_DELTA_DEG,
            description = "Distance of each orientation of a pair from the boundary, degrees (default:"
                    + " ${DEFAULT-VALUE}).")
    double jumpDeltaDeg;

    @Option(names = "--jump-seed", paramLabel = "SEED", defaultValue = "1",
            description = "Seed of the --boundary-jump directions (default: ${DEFAULT-VALUE}).")
    long jumpSeed;

    @Override
    public Integer call() {
        if (!(thresholdDeg >= 0 && thresholdDeg <= 180)) {
            throw new CliException(ExitCodes.USAGE, "--threshold must be in [0, 180] degrees, got " + thresholdDeg);
        }
        if (boundaryJump && jumpDraws < 1) {
            throw new CliException(ExitCodes.USAGE, "--jump-pairs must be at least 1, got " + jumpDraws);
        }
        if (boundaryJump && !(jumpDeltaDeg > 0 && jumpDeltaDeg <= 5)) {
            throw new CliException(ExitCodes.USAGE, "--jump-delta must be in (0, 5] degrees, got " + jumpDeltaDeg);
        }
        NetFile nf = NetFile.read(net);
        if (noDeadZone) {
            nf = nf.withDeadZone(DeadZone.NONE);
        }
        if (out != null) {
            Outputs.checkFile(out, force); // before reading a possibly large dataset
        }
        DatasetCsv.FileOrder file = DatasetCsv.readWithOrder(data);
        Dataset dataset = file.dataset();
        TargetKind inferred = dataset.all().inferTarget();
        if (inferred != null && inferred != nf.target()) {
            // the metrics would compare the network's outputs with targets of another kind: meaningless
            throw new CliException(ExitCodes.BAD_INPUT, data + ": its targets are " + inferred.label()
                    + " quaternions, but the net outputs " + nf.target().label() + " quaternions (io.target)");
        }
        TargetHemisphere sheet = dataset.all().inferTargetHemisphere(nf.target());
        if (sheet != null && sheet != nf.targetHemisphere()) {
            // SSE would compare outputs on one sheet with targets on the other
            throw new CliException(ExitCodes.BAD_INPUT, data + ": its targets are on the " + sheet.label()
                    + " hemisphere, but the net's are on the " + nf.targetHemisphere().label()
                    + " hemisphere (io.targetHemisphere)");
        }
        Map<Split, double[][]> outputs = new EnumMap<>(Split.class);
        Map<Split, ErrorReport> reports = new EnumMap<>(Split.class);
        Map<Split, ValidTurns> turns = new EnumMap<>(Split.class);
        Map<Split, ErrorReport[]> byClass = new EnumMap<>(Split.class), bySteepness = new EnumMap<>(Split.class);
        TrainingDomain.Counter domain = TrainingDomain.of(nf).counter(nf.limbAxis());
        for (Split s : Split.values()) {
            PatternSet set = dataset.split(s);
            if (!set.isEmpty()) {
                double[][] o = nf.outputs(set);
                outputs.put(s, o);
                reports.put(s, Metrics.evaluate(set, o, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                        nf.limbAxis(), thresholdDeg, nf.deadZone()));
                byClass.put(s, new ErrorReport[] {
                    Metrics.evaluateClass(set, o, false, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                            nf.limbAxis(), thresholdDeg, nf.deadZone()),
                    Metrics.evaluateClass(set, o, true, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                            nf.limbAxis(), thresholdDeg, nf.deadZone())});
                turns.put(s, ValidTurns.of(set, Metrics.turns(set, o, nf.target(), nf.inputMode(), nf.limbAxis(),
                        nf.deadZone())));
                boolean[] steep = SteepPatterns.of(nf.joint(), set), others = new boolean[steep.length];
                for (int i = 0; i < steep.length; i++) {
                    others[i] = !steep[i];
                }
                bySteepness.put(s, new ErrorReport[] {
                    Metrics.evaluateWhere(set, o, steep, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                            nf.limbAxis(), thresholdDeg, nf.deadZone()),
                    Metrics.evaluateWhere(set, o, others, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                            nf.limbAxis(), thresholdDeg, nf.deadZone())});
                double[][] in = set.inputs();
                for (int i = 0; i < set.size(); i++) {
                    domain.add(in[0][i], in[1][i], in[2][i], in[3][i]);
                }
            }
        }
        if (reports.isEmpty()) {
            throw new CliException(ExitCodes.BAD_INPUT, data + ": the file has no patterns");
        }
        String warning = domain.warning(net.toString());
        if (warning != null) {
            spec.commandLine().getErr().println("evojoint: " + warning);
            spec.commandLine().getErr().flush();
        }
        if (out != null) {
            NetOutputsCsv.write(out, file, outputs);
        }
        BoundaryJump jump = boundaryJump ? BoundaryJump.measure(new NetworkCorrector(nf), jumpDraws, jumpDeltaDeg,
                jumpSeed) : null;
        PrintWriter w = spec.commandLine().getOut();
        if (json) {
            w.print(Json.write(EvalReport.json(reports, byClass, bySteepness, turns, jump)));
        } else {
            EvalReport.print(w, "evaluation of " + net + " on " + data, nf, reports, byClass, bySteepness, turns,
                    jump);
            if (out != null) {
                w.println("wrote " + out);
            }
        }
        return ExitCodes.OK;
    }
}
