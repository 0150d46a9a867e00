package org.evojoint.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ThreadFactory;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.evolution.Evaluation;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionProblem;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Fitness;
import org.evojoint.evolution.GeneticAlgorithm;
import org.evojoint.evolution.Individual;
import org.evojoint.evolution.RunControl;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.io.OutputPathException;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;

/**
 * An evolution run in a directory: the configuration, its dataset, the GA, and the files it leaves.
 *
 * <ul>
 *   <li>{@code config.json}: the resolved configuration, written first;</li>
 *   <li>{@code dataset.csv}: the generated dataset, so that resuming and viewing read it instead of generating
 *       it again;</li>
 *   <li>{@code checkpoint.json}: the {@link EvolutionState} after every generation (atomically, with a
 *       checksum);</li>
 *   <li>{@code generations.csv}: the statistics of every generation so far (rewritten with the checkpoint);</li>
 *   <li>{@code best-net.json} and {@code summary.json}: when the run completes;</li>
 *   <li>{@code run.lock}: the write lock ({@link RunLock}).</li>
 * </ul>
 * A run interrupted at any point resumes from its last checkpoint to the result an uninterrupted run gives.
 *
 * <p>An {@code EvolutionRun} holds its directory's write lock from {@link #create} or {@link #open} until
 * {@link #close}: a second writer, in this process or another, is refused with a
 * {@link RunDirectory.LockedException}. Opening for writing also removes the temporary files an atomic write of
 * one of the run's files left behind when a process was killed ({@link #removedTemporaryFiles()}). To follow a
 * run without writing, use {@link RunView}.
 */
public final class EvolutionRun implements AutoCloseable {

    public static final String CONFIG = "config.json";
    public static final String DATASET = RunDataset.FILE;
    public static final String CHECKPOINT = "checkpoint.json";
    public static final String GENERATIONS = "generations.csv";
    public static final String BEST_NET = "best-net.json";
    public static final String SUMMARY = "summary.json";
    public static final String LOCK = RunLock.FILE;
    static final List<String> FILES = List.of(CONFIG, DATASET, CHECKPOINT, GENERATIONS, BEST_NET, SUMMARY);
    private static final String ADVICE = "pass --force to start a new run there (or resume the run in it)";

    private final RunConfig config;
    private final Path dir;
    private final String digest;
    private final GenomeLayout layout;
    private final RunLock lock;
    private final List<Path> removedTemporaryFiles;
    private RunDataset.Loaded data; // guarded by this: set by create, or loaded on first need
    private boolean closed;

    private EvolutionRun(RunConfig config, Path dir, RunLock lock, List<Path> removed) {
        this.config = config;
        this.dir = dir;
        this.digest = Sha256.of(ConfigWriter.toJsonString(config));
        this.layout = genomeLayout(config);
        this.lock = lock;
        this.removedTemporaryFiles = List.copyOf(removed);
    }

    /** The layout of every genome of a run of {@code config}: four inputs and four outputs, a quaternion each. */
    public static GenomeLayout genomeLayout(RunConfig config) {
        return new GenomeLayout(4, 4, config.evolution(), config.training());
    }

    /**
     * Prepares a new run in {@code dir}: refuses a non-empty directory unless {@code force}, in which case the
     * files of an earlier run are removed (other files are left alone), then takes the lock and writes
     * {@code config.json} and {@code dataset.csv}. A directory another run is writing to is refused, forced or
     * not.
     */
    public static EvolutionRun create(RunConfig config, Path dir, boolean force) {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new OutputPathException(dir, "exists and is not a directory; give a directory for the run");
        }
        AtomicFiles.checkCreatable(dir, dir);
        if (!force && !isEmpty(dir)) { // before the lock file would make it so
            throw new RunDirectory.NotEmptyException(dir + " is not empty; " + ADVICE);
        }
        RunLock lock = RunLock.acquire(createDirectories(dir));
        try {
            RunDirectory.prepare(dir, force, FILES, ADVICE, List.of(LOCK));
            EvolutionRun run = new EvolutionRun(config, dir, lock, RunDirectory.removeTemporaryFiles(dir, FILES));
            RunDataset.Loaded d = RunDataset.generate(config); // first: a configuration it refuses writes nothing
            DeadZoneCalibration.check(config, d.data());
            AtomicFiles.writeString(dir.resolve(CONFIG), ConfigWriter.toJsonString(config));
            RunDataset.write(d, dir.resolve(DATASET));
            run.data = d;
            return run;
        } catch (RuntimeException e) {
            lock.close();
            throw e;
        }
    }

    /** Opens the run in {@code dir} for resuming: takes its lock and reads its configuration. */
    public static EvolutionRun open(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new InputFileException(dir, "no such run directory");
        }
        if (!Files.exists(dir.resolve(CONFIG))) {
            throw new InputFileException(dir, "is not a run directory (it has no " + CONFIG + ")");
        }
        RunLock lock = RunLock.acquire(dir);
        try {
            List<Path> removed = RunDirectory.removeTemporaryFiles(dir, FILES);
            return new EvolutionRun(ConfigReader.read(dir.resolve(CONFIG)), dir, lock, removed);
        } catch (RuntimeException e) {
            lock.close();
            throw e;
        }
    }

    private static boolean isEmpty(Path dir) {
        if (!Files.isDirectory(dir)) {
            return true;
        }
        try (Stream<Path> s = Files.list(dir)) {
            return s.allMatch(p -> p.getFileName().toString().equals(LOCK));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + dir + ": " + e.getMessage(), e);
        }
    }

    private static Path createDirectories(Path dir) {
        try {
            return Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot create " + dir + ": " + e.getMessage(), e);
        }
    }

    public RunConfig config() {
        return config;
    }

    public Path directory() {
        return dir;
    }

    /** The temporary files of interrupted writes that opening this run removed (usually none). */
    public List<Path> removedTemporaryFiles() {
        return removedTemporaryFiles;
    }

    /** The run's dataset: as generated by {@link #create}, or read from {@code dataset.csv} (see {@link #open}). */
    public synchronized Dataset data() {
        return data != null ? data.data() : loaded(checkpointRoot()).data();
    }

    public GenomeLayout layout() {
        return layout;
    }

    public double mutationRate() {
        return GeneticAlgorithm.mutationRate(config.evolution(), layout.length());
    }

    /** Whether the run already has its final results. */
    public boolean isComplete() {
        return Files.exists(dir.resolve(SUMMARY)) && Files.exists(dir.resolve(BEST_NET));
    }

    /**
     * The state saved in the checkpoint, or null if there is none yet. Refuses (one-line
     * {@link InputFileException} naming the file) a checkpoint written for another configuration, or one whose
     * checksum does not match its content.
     */
    public EvolutionState checkpoint() {
        JsonNode root = checkpointRoot();
        return root == null ? null : CheckpointJson.fromJson(root, layout, dir.resolve(CHECKPOINT));
    }

    private JsonNode checkpointRoot() {
        return readCheckpoint(dir, digest);
    }

    static JsonNode readCheckpoint(Path dir, String configDigest) {
        Path cp = dir.resolve(CHECKPOINT);
        if (!Files.exists(cp)) {
            return null;
        }
        JsonNode root = Json.readTree(cp);
        if (!configDigest.equals(CheckpointJson.digest(root))) {
            throw new InputFileException(cp, "was written for a different configuration than " + dir.resolve(CONFIG)
                    + "; was config.json edited?");
        }
        CheckpointJson.verify(root, cp);
        return root;
    }

    /**
     * The dataset, loaded once: without a checkpoint nothing was computed from it yet, so it is generated again
     * (and {@code dataset.csv} rewritten); with one, it is read from {@code dataset.csv} and must be the dataset
     * the checkpoint records.
     */
    private synchronized RunDataset.Loaded loaded(JsonNode checkpoint) {
        if (data == null) {
            if (checkpoint == null) {
                data = RunDataset.generate(config);
                RunDataset.write(data, dir.resolve(DATASET));
            } else {
                data = RunDataset.load(dir, config, CheckpointJson.datasetDigest(checkpoint), true);
            }
        }
        return data;
    }

    /** {@link #run(int, EvolutionListener, RunControl)} without outside control. */
    public EvolutionResult run(int threads, EvolutionListener listener) throws InterruptedException {
        return run(threads, listener, new RunControl());
    }

    /**
     * Runs (or continues from the checkpoint) to the configured number of generations with {@code threads}
     * worker threads, checkpointing after every generation, then writes the best net and the summary.
     *
     * <p>{@code control} can pause the run between generations and stop it. A stopped run abandons the
     * generation in progress and returns at once with the result of the generations completed so far:
     * {@link EvolutionResult#completed()} is false, {@code generations} counts the completed generations, and
     * the best network and its metrics are those of the best individual of those generations. It writes neither
     * {@code best-net.json} nor {@code summary.json}; its checkpoint is that of its last completed generation, so
     * {@link #open} (or {@code evojoint resume}) continues it to the uninterrupted result. A run stopped before
     * completing its first generation has no result: it throws {@link CancellationException}.
     *
     * @throws InterruptedException when the calling thread is interrupted (as by Ctrl-C); the run can be resumed
     *                              from its last checkpoint
     */
    public EvolutionResult run(int threads, EvolutionListener listener, RunControl control)
            throws InterruptedException {
        return run(threads, listener, control, true);
    }

    /**
     * {@link #run(int, EvolutionListener, RunControl)}, with the wall times and the thread count left out of the
     * run's files when {@code timed} is false: every time in {@code checkpoint.json}, {@code generations.csv} and
     * {@code summary.json} is then 0, and {@code summary.json}'s {@code threads} is 0 (not recorded), so that the
     * files depend on the configuration alone and two runs of it are equal byte for byte (a sweep's cells are run
     * so, and keep their times elsewhere).
     */
    public EvolutionResult run(int threads, EvolutionListener listener, RunControl control, boolean timed)
            throws InterruptedException {
        synchronized (this) {
            if (closed) {
                throw new IllegalStateException("the run in " + dir + " is closed");
            }
        }
        JsonNode root = checkpointRoot();
        EvolutionState start = root == null ? null : CheckpointJson.fromJson(root, layout, dir.resolve(CHECKPOINT));
        RunDataset.Loaded d = loaded(root);
        EvolutionProblem problem = new EvolutionProblem(layout, fed(config, d.data().train()),
                fed(config, d.data().validation()), config.training(),
                new Fitness(config.evolution().regularizationWeight()));
        GeneticAlgorithm ga = timed ? new GeneticAlgorithm(problem, config.evolution())
                : new GeneticAlgorithm(problem, config.evolution(), () -> 0L);
        ExecutorService pool = Executors.newFixedThreadPool(threads, daemonThreads());
        EvolutionListener saver = new Checkpointing(dir, digest, d.digest(), listener);
        EvolutionState end;
        try {
            if (start != null) {
                GenerationsCsv.write(dir.resolve(GENERATIONS), start.history());
            }
            end = ga.run(start, pool, saver, control);
        } finally {
            pool.shutdownNow();
        }
        if (end == null) {
            throw new CancellationException("the run in " + dir + " was stopped before its first generation completed");
        }
        boolean completed = end.generation() + 1 >= config.evolution().generations();
        EvolutionResult result = result(config, d.data(), end, timed ? threads : 0, mutationRate(), layout.length(),
                completed);
        if (completed) {
            new NetFile(result.network(), config.dataset().target(), config.dataset().targetHemisphere(),
                    config.dataset().inputMode(), config.limbAxis(), config.constraint(),
                    ResultJson.provenance(config, result), DeadZoneCalibration.of(config, result.network(), d.data()))
                    .write(dir.resolve(BEST_NET));
            AtomicFiles.writeString(dir.resolve(SUMMARY), Json.write(ResultJson.summary(result)));
        }
        return result;
    }

    /** The result of the run that reached {@code end}: its best individual, measured on every split. */
    static EvolutionResult result(RunConfig config, Dataset data, EvolutionState end, int threads,
                                  double mutationRate, int genomeBits, boolean completed) {
        Individual bestIndividual = end.best();
        Evaluation best = bestIndividual.evaluation();
        Network net = best.network().foldGains();
        // train and validation are never empty in an evolution; an empty test split is left out; the metrics are
        // those of the net file, its dead zone applied
        Map<Split, ErrorReport> metrics = Metrics.evaluateSplits(net, data, config.dataset().target(),
                config.dataset().targetHemisphere(), config.dataset().inputMode(), config.limbAxis(),
                Metrics.DEFAULT_THRESHOLD_DEG, DeadZoneCalibration.of(config, net, data));
        return new EvolutionResult(config.name(), completed, end.generation() + 1, config.evolution().population(),
                config.evolution().seed(), config.dataset().seed(), end.bestGeneration(), best.fitness(),
                bestIndividual.genome(), net, best.hidden(), best.links(), best.epochs(), best.epochBudget(),
                best.initialStep(), metrics, end.elapsedSeconds(), threads, mutationRate, genomeBits);
    }

    /**
     * The patterns the network is trained and scored on: those of the input mode ({@link InputMode#trainingSet}),
     * fed as it feeds them ({@link InputMode#fed}).
     */
    private static PatternSet fed(RunConfig config, PatternSet set) {
        InputMode mode = config.dataset().inputMode();
        return mode.fed(mode.trainingSet(set, config.dataset().target(), config.dataset().targetHemisphere(),
                config.limbAxis()), config.limbAxis());
    }

    private static ThreadFactory daemonThreads() {
        return r -> {
            Thread t = new Thread(r, "evojoint-worker");
            t.setDaemon(true);
            return t;
        };
    }

    /** Releases the directory's lock; the run can no longer be run. Idempotent. */
    @Override
    public synchronized void close() {
        if (!closed) {
            closed = true;
            lock.close();
        }
    }
}
