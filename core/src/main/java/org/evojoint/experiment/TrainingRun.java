package org.evojoint.experiment;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;

import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.io.AtomicFiles;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
import org.evojoint.training.TrainingListener;
import org.evojoint.training.TrainingResult;
import org.evojoint.training.WeightInit;

/**
 * Trains one fixed topology (no evolution) and writes {@code trained-net.json}, {@code training.csv}
 * ({@code epoch,sse,mse}: epoch 0 is the initial network) and the resolved {@code config.json}.
 */
public final class TrainingRun {

    public static final String NET = "trained-net.json";
    public static final String CURVE = "training.csv";

    private TrainingRun() {
    }

    /** The default topology: every input to every hidden node, every hidden node to every output. */
    public static Topology defaultTopology(RunConfig c) {
        return Topology.layered(4, c.training().hidden(), 4, c.evolution().hiddenActivation(),
                c.evolution().outputActivation());
    }

    /**
     * Trains {@code init} (its topology and weights), or the default topology with weights drawn from
     * {@code seed} when {@code init} is null, on the train split of {@code data}; reports metrics on every
     * non-empty split, and writes the run's files.
     */
    public static TrainingSummary run(RunConfig config, Dataset data, Network init, long seed, Path dir,
                                      boolean force) {
        return run(config, data, init, seed, dir, force, TrainingListener.NONE);
    }

    /**
     * Like {@link #run(RunConfig, Dataset, Network, long, Path, boolean)}, telling {@code listener} every epoch's
     * training SSE (for a live training curve). When the listener cancels, the run writes nothing and throws
     * {@link CancellationException}.
     */
    public static TrainingSummary run(RunConfig config, Dataset data, Network init, long seed, Path dir,
                                      boolean force, TrainingListener listener) {
        DeadZoneCalibration.check(config, data);
        RunDirectory.prepare(dir, force, List.of(NET, CURVE, EvolutionRun.CONFIG), "pass --force to write into it");
        TrainingConfig tc = config.training();
        Topology t = init != null ? init.topology() : defaultTopology(config);
        double[] w0 = init != null ? init.parameters()
                : WeightInit.initialize(t, tc.weightInit(), tc.initRange(), Rng.stream(seed, 2));
        long t0 = System.nanoTime();
        InputMode mode = config.dataset().inputMode();
        PatternSet fed = mode.fed(mode.trainingSet(data.train(), config.dataset().target(),
                config.dataset().targetHemisphere(), config.limbAxis()), config.limbAxis());
        TrainingResult r = tc.trainer().train(t, w0, fed, tc.maxEpochs(), tc.rprop().initialStep(), listener);
        if (r.cancelled()) {
            throw new CancellationException("the training was cancelled after " + r.epochs() + " epochs");
        }
        double seconds = (System.nanoTime() - t0) / 1e9;
        Network net = Network.of(t, r.params());
        DeadZone zone = DeadZoneCalibration.of(config, net.foldGains(), data);
        Map<Split, ErrorReport> metrics = Metrics.evaluateSplits(net, data, config.dataset().target(),
                config.dataset().targetHemisphere(), mode, config.limbAxis(), Metrics.DEFAULT_THRESHOLD_DEG, zone);
        TrainingSummary summary = new TrainingSummary(net, r.epochs(), r.stopped(), r.mse(), t.hiddenCount(),
                t.linkCount(), seconds, metrics, r.trajectory());
        AtomicFiles.writeString(dir.resolve(EvolutionRun.CONFIG), ConfigWriter.toJsonString(config));
        new NetFile(net, config.dataset().target(), config.dataset().targetHemisphere(), mode, config.limbAxis(),
                config.constraint(), ResultJson.provenance(config, seed, summary), zone).write(dir.resolve(NET));
        double denom = (double) data.train().size() * t.outputCount();
        double[] traj = r.trajectory();
        AtomicFiles.writeText(dir.resolve(CURVE), w -> {
            w.write("epoch,sse,mse\n");
            for (int e = 0; e < traj.length; e++) {
                w.write(e + "," + traj[e] + "," + traj[e] / denom + "\n");
            }
        });
        return summary;
    }
}
