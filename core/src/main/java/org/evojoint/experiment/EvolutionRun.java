package org.evojoint.experiment;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ThreadFactory;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.evolution.Evaluation;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionProblem;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Fitness;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.evolution.GeneticAlgorithm;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.Network;

/**
 * An evolution run in a directory: the configuration, generated data, the GA, and the files it leaves.
 *
 * <ul>
 *   <li>{@code config.json}: the resolved configuration, written first;</li>
 *   <li>{@code checkpoint.json}: the {@link EvolutionState} after every generation (atomically);</li>
 *   <li>{@code generations.csv}: the statistics of every generation so far (rewritten with the checkpoint);</li>
 *   <li>{@code best-net.json} and {@code summary.json}: when the run completes.</li>
 * </ul>
 * A run interrupted at any point resumes from its last checkpoint to the result an uninterrupted run gives.
 */
public final class EvolutionRun {

    public static final String CONFIG = "config.json";
    public static final String CHECKPOINT = "checkpoint.json";
    public static final String GENERATIONS = "generations.csv";
    public static final String BEST_NET = "best-net.json";
    public static final String SUMMARY = "summary.json";
    static final List<String> FILES = List.of(CONFIG, CHECKPOINT, GENERATIONS, BEST_NET, SUMMARY);

    private final RunConfig config;
    private final Path dir;
    private final String digest;
    private final Dataset data;
    private final GenomeLayout layout;
    private final GeneticAlgorithm ga;

    private EvolutionRun(RunConfig config, Path dir) {
        this.config = config;
        this.dir = dir;
        this.digest = digest(ConfigWriter.toJsonString(config));
        this.data = DatasetGenerator.generate(config.joint(), config.dataset());
        this.layout = new GenomeLayout(4, 4, config.evolution(), config.training());
        InputMode mode = config.dataset().inputMode();
        EvolutionProblem problem = new EvolutionProblem(layout, fed(mode, data.train()), fed(mode, data.validation()),
                config.training(),
                new Fitness(config.evolution().regularizationWeight()));
        this.ga = new GeneticAlgorithm(problem, config.evolution());
    }

    /**
     * Prepares a new run in {@code dir}: refuses a non-empty directory unless {@code force}, in which case the
     * files of an earlier run are removed (other files are left alone), then writes {@code config.json}.
     */
    public static EvolutionRun create(RunConfig config, Path dir, boolean force) {
        RunDirectory.prepare(dir, force, FILES, "pass --force to start a new run there (or resume the run in it)");
        EvolutionRun run = new EvolutionRun(config, dir);
        AtomicFiles.writeString(dir.resolve(CONFIG), ConfigWriter.toJsonString(config));
        return run;
    }

    /** Opens the run in {@code dir} for resuming. */
    public static EvolutionRun open(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new InputFileException(dir, "no such run directory");
        }
        RunConfig config = ConfigReader.read(dir.resolve(CONFIG));
        return new EvolutionRun(config, dir);
    }

    public RunConfig config() {
        return config;
    }

    public Path directory() {
        return dir;
    }

    public Dataset data() {
        return data;
    }

    public GenomeLayout layout() {
        return layout;
    }

    public double mutationRate() {
        return ga.mutationRate();
    }

    /** Whether the run already has its final results. */
    public boolean isComplete() {
        return Files.exists(dir.resolve(SUMMARY)) && Files.exists(dir.resolve(BEST_NET));
    }

    /** The state saved in the checkpoint, or null if there is none yet. */
    public EvolutionState checkpoint() {
        Path cp = dir.resolve(CHECKPOINT);
        if (!Files.exists(cp)) {
            return null;
        }
        JsonNode root = Json.readTree(cp);
        if (!digest.equals(CheckpointJson.digest(root))) {
            throw new InputFileException(cp, "was written for a different configuration than " + dir.resolve(CONFIG)
                    + "; was config.json edited?");
        }
        return CheckpointJson.fromJson(root, layout, cp);
    }

    /**
     * Runs (or continues from the checkpoint) to the configured number of generations with {@code threads}
     * worker threads, checkpointing after every generation, then writes the best net and the summary.
     */
    public ObjectNode run(int threads, EvolutionListener listener) throws InterruptedException {
        EvolutionState start = checkpoint();
        ExecutorService pool = Executors.newFixedThreadPool(threads, daemonThreads());
        EvolutionListener saver = new EvolutionListener() {
            @Override
            public void generationStarted(int generation, int generations) {
                listener.generationStarted(generation, generations);
            }

            @Override
            public void individualEvaluated(int generation, int done, int total) {
                listener.individualEvaluated(generation, done, total);
            }

            @Override
            public void generationCompleted(GenerationStats stats, EvolutionState state) {
                AtomicFiles.writeString(dir.resolve(CHECKPOINT), Json.write(CheckpointJson.toJson(state, digest)));
                GenerationsCsv.write(dir.resolve(GENERATIONS), state.history());
                listener.generationCompleted(stats, state);
            }
        };
        EvolutionState end;
        try {
            if (start != null) {
                GenerationsCsv.write(dir.resolve(GENERATIONS), start.history());
            }
            end = ga.run(start, pool, saver);
        } finally {
            pool.shutdownNow();
        }
        return finish(end, threads);
    }

    private ObjectNode finish(EvolutionState end, int threads) {
        Evaluation best = end.best().evaluation();
        Network net = Network.of(best.topology(), best.params()).foldGains();
        ObjectNode summary = JsonNodeFactory.instance.objectNode();
        summary.put("name", config.name());
        summary.put("generations", end.generation() + 1);
        summary.put("population", config.evolution().population());
        summary.put("evolutionSeed", config.evolution().seed());
        summary.put("datasetSeed", config.dataset().seed());
        summary.put("bestGeneration", end.bestGeneration());
        summary.put("fitness", best.fitness());
        ObjectNode network = summary.putObject("network");
        network.put("hidden", best.hidden());
        network.put("links", best.links());
        network.put("epochs", best.epochs());
        network.put("epochBudget", best.epochBudget());
        network.put("initialStep", best.initialStep());
        ObjectNode metrics = summary.putObject("metrics");
        metrics.set("train", RunSummary.metrics(evaluate(net, data.train())));
        metrics.set("validation", RunSummary.metrics(evaluate(net, data.validation())));
        if (!data.test().isEmpty()) {
            metrics.set("test", RunSummary.metrics(evaluate(net, data.test())));
        }
        summary.put("wallSeconds", end.elapsedSeconds());
        summary.put("threads", threads);
        summary.put("mutationRate", ga.mutationRate());
        summary.put("genomeBits", layout.length());
        ObjectNode provenance = JsonNodeFactory.instance.objectNode();
        provenance.put("createdBy", "evojoint evolve");
        provenance.set("config", ConfigWriter.toJson(config));
        provenance.put("evolutionSeed", config.evolution().seed());
        provenance.put("generation", end.bestGeneration());
        provenance.put("fitness", best.fitness());
        provenance.set("metrics", metrics.deepCopy());
        new NetFile(net, config.dataset().target(), config.dataset().inputMode(), config.limbAxis(),
                config.constraint(), provenance)
                .write(dir.resolve(BEST_NET));
        AtomicFiles.writeString(dir.resolve(SUMMARY), Json.write(summary));
        return summary;
    }

    private ErrorReport evaluate(Network net, PatternSet set) {
        return Metrics.evaluate(net, set, config.dataset().target(), config.dataset().inputMode(), config.limbAxis(),
                Metrics.DEFAULT_THRESHOLD_DEG);
    }

    /** The patterns the network is trained and scored on: those of the input mode ({@link InputMode#trainingSet}). */
    private PatternSet fed(InputMode mode, PatternSet set) {
        return mode.trainingSet(set, config.dataset().target(), config.limbAxis());
    }

    private static ThreadFactory daemonThreads() {
        return r -> {
            Thread t = new Thread(r, "evojoint-worker");
            t.setDaemon(true);
            return t;
        };
    }

    static String digest(String text) {
        try {
            byte[] h = MessageDigest.getInstance("SHA-256").digest(text.getBytes(StandardCharsets.UTF_8));
            StringBuilder sb = new StringBuilder();
            for (byte b : h) {
                sb.append(String.format("%02x", b));
            }
            return sb.toString();
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }
}
