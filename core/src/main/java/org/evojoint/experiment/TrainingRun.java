package org.evojoint.experiment;

import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.io.AtomicFiles;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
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
     * non-empty split.
     */
    public static ObjectNode run(RunConfig config, Dataset data, Network init, long seed, Path dir, boolean force) {
        RunDirectory.prepare(dir, force, List.of(NET, CURVE, EvolutionRun.CONFIG), "pass --force to write into it");
        TrainingConfig tc = config.training();
        Topology t = init != null ? init.topology() : defaultTopology(config);
        double[] w0 = init != null ? init.parameters()
                : WeightInit.initialize(t, tc.weightInit(), tc.initRange(), Rng.stream(seed, 2));
        long t0 = System.nanoTime();
        InputMode mode = config.dataset().inputMode();
        PatternSet fed = mode.trainingSet(data.train(), config.dataset().target(), config.limbAxis());
        TrainingResult r = tc.trainer().train(t, w0, fed, tc.maxEpochs(), tc.rprop().initialStep());
        double seconds = (System.nanoTime() - t0) / 1e9;
        Network net = Network.of(t, r.params());
        ObjectNode summary = JsonNodeFactory.instance.objectNode();
        summary.put("epochs", r.epochs());
        summary.put("stopped", r.stopped());
        summary.put("trainingMse", r.mse());
        summary.put("hidden", t.hiddenCount());
        summary.put("links", t.linkCount());
        summary.put("seconds", seconds);
        ObjectNode metrics = summary.putObject("metrics");
        for (Split s : Split.values()) {
            if (!data.split(s).isEmpty()) {
                var set = data.split(s);
                metrics.set(s.label(), RunSummary.metrics(Metrics.evaluate(net, set, config.dataset().target(), mode,
                        config.limbAxis(), Metrics.DEFAULT_THRESHOLD_DEG)));
            }
        }
        ObjectNode provenance = JsonNodeFactory.instance.objectNode();
        provenance.put("createdBy", "evojoint train");
        provenance.set("config", ConfigWriter.toJson(config));
        provenance.put("seed", seed);
        provenance.put("epochs", r.epochs());
        provenance.set("metrics", metrics.deepCopy());
        AtomicFiles.writeString(dir.resolve(EvolutionRun.CONFIG), ConfigWriter.toJsonString(config));
        new NetFile(net, config.dataset().target(), mode, config.limbAxis(), config.constraint(), provenance)
                .write(dir.resolve(NET));
        double denom = (double) data.train().size() * t.outputCount();
        AtomicFiles.writeText(dir.resolve(CURVE), w -> {
            w.write("epoch,sse,mse\n");
            double[] traj = r.trajectory();
            for (int e = 0; e < traj.length; e++) {
                w.write(e + "," + traj[e] + "," + traj[e] / denom + "\n");
            }
        });
        return summary;
    }
}
