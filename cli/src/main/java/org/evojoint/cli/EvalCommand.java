package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.Callable;

import org.evojoint.correction.TrainingDomain;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;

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

    @Override
    public Integer call() {
        if (!(thresholdDeg >= 0 && thresholdDeg <= 180)) {
            throw new CliException(ExitCodes.USAGE, "--threshold must be in [0, 180] degrees, got " + thresholdDeg);
        }
        NetFile nf = NetFile.read(net);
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
        TrainingDomain.Counter domain = TrainingDomain.of(nf).counter(nf.limbAxis());
        for (Split s : Split.values()) {
            PatternSet set = dataset.split(s);
            if (!set.isEmpty()) {
                // the network is fed as its input mode says: the inputs, or their swings
                double[][] fed = nf.inputMode().trainingSet(set, nf.target(), nf.targetHemisphere(), nf.limbAxis())
                        .inputs();
                double[][] o = nf.network().forward(fed, set.size());
                outputs.put(s, o);
                reports.put(s, Metrics.evaluate(set, o, nf.target(), nf.targetHemisphere(), nf.inputMode(),
                        nf.limbAxis(), thresholdDeg));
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
        PrintWriter w = spec.commandLine().getOut();
        if (json) {
            w.print(Json.write(EvalReport.json(reports)));
        } else {
            EvalReport.print(w, "evaluation of " + net + " on " + data, nf, reports);
            if (out != null) {
                w.println("wrote " + out);
            }
        }
        return ExitCodes.OK;
    }
}
