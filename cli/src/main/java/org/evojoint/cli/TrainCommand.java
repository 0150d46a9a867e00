package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.experiment.ResultJson;
import org.evojoint.experiment.RunDirectory;
import org.evojoint.experiment.TrainingRun;
import org.evojoint.experiment.TrainingSummary;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint train CONFIG.json --out DIR}: RPROP training of one fixed topology. */
@Command(name = "train", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Train one fixed topology with RPROP: by default a layered all-to-all network whose hidden"
                + " layer has as many nodes as training.hidden says, or else the topology and initial weights of"
                + " --net. Writes DIR/trained-net.json, DIR/training.csv (epoch,sse,mse) and DIR/config.json.")
final class TrainCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "CONFIG.json", description = "Run configuration (training section).")
    Path config;

    @Option(names = "--data", paramLabel = "FILE.csv",
            description = "Train on this dataset file's train split instead of the configuration's dataset.")
    Path data;

    @Option(names = "--net", paramLabel = "INIT.json", description = "Start from this net's topology and weights.")
    Path net;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "DIR", description = "Output directory.")
    Path out;

    @Option(names = "--seed", paramLabel = "S", description = "Seed of the initial weights (default: evolution.seed).")
    Long seed;

    @Option(names = {"-f", "--force"}, description = "Write into DIR even if it is not empty.")
    boolean force;

    @Option(names = "--json", description = "Print the summary as JSON.")
    boolean json;

    @Override
    public Integer call() {
        RunConfig rc = ConfigReader.read(config);
        Network init = null;
        if (net != null) {
            NetFile nf = NetFile.read(net);
            if (nf.target() != rc.dataset().target()) {
                throw new CliException(ExitCodes.BAD_INPUT, net + ": the net's target is " + nf.target().label()
                        + " but the configuration's dataset.target is " + rc.dataset().target().label());
            }
            if (nf.targetHemisphere() != rc.dataset().targetHemisphere()) {
                throw new CliException(ExitCodes.BAD_INPUT, net + ": the net's target hemisphere is "
                        + nf.targetHemisphere().label() + " but the configuration's dataset.targetHemisphere is "
                        + rc.dataset().targetHemisphere().label());
            }
            if (nf.inputMode() != rc.dataset().inputMode()) {
                // training would feed it inputs of the configuration's mode and record that mode in the result
                throw new CliException(ExitCodes.BAD_INPUT, net + ": the net's input mode is "
                        + nf.inputMode().label() + " but the configuration's dataset.inputMode is "
                        + rc.dataset().inputMode().label());
            }
            init = nf.network();
        }
        Dataset d = data != null ? DatasetCsv.read(data) : DatasetGenerator.generate(rc.joint(), rc.dataset());
        if (d.train().isEmpty()) {
            throw new CliException(ExitCodes.BAD_INPUT, (data != null ? data : config) + ": there are no train patterns");
        }
        TargetKind inferred = data != null ? d.all().inferTarget() : null;
        if (inferred != null && inferred != rc.dataset().target()) {
            // the net would learn targets of one kind and be labelled with the other: refused, as eval does
            throw new CliException(ExitCodes.BAD_INPUT, data + ": its targets are " + inferred.label()
                    + " quaternions, but the configuration's dataset.target is " + rc.dataset().target().label());
        }
        TargetHemisphere sheet = data != null ? d.all().inferTargetHemisphere(rc.dataset().target()) : null;
        if (sheet != null && sheet != rc.dataset().targetHemisphere()) {
            throw new CliException(ExitCodes.BAD_INPUT, data + ": its targets are on the " + sheet.label()
                    + " hemisphere, but the configuration's dataset.targetHemisphere is "
                    + rc.dataset().targetHemisphere().label());
        }
        TrainingSummary summary;
        try {
            summary = TrainingRun.run(rc, d, init, seed != null ? seed : rc.evolution().seed(), out, force);
        } catch (RunDirectory.NotEmptyException e) {
            throw new CliException(ExitCodes.OUTPUT_EXISTS, e.getMessage());
        }
        PrintWriter w = spec.commandLine().getOut();
        if (json) {
            w.print(Json.write(ResultJson.summary(summary)));
            return ExitCodes.OK;
        }
        w.printf(Locale.ROOT, "trained %d hidden nodes, %d links for %d epochs%s in %.2f s; training MSE %.4e%n",
                summary.hidden(), summary.links(), summary.epochs(),
                summary.stopped() ? " (stopping error reached)" : "", summary.seconds(), summary.trainingMse());
        RunReport.metricsTable(w, summary.metrics());
        RunReport.deadZone(w, rc, NetFile.read(out.resolve(TrainingRun.NET)).deadZone(),
                DeadZoneCalibration.tail(rc, summary.network().foldGains(), d));
        w.println("wrote " + out.resolve(TrainingRun.NET) + " and " + out.resolve(TrainingRun.CURVE));
        return ExitCodes.OK;
    }
}
