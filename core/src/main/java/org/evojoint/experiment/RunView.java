package org.evojoint.experiment;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.evolution.GeneticAlgorithm;
import org.evojoint.evolution.Member;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;

/**
 * A read-only snapshot of a run directory, for a viewer: the configuration, the statistics of every generation,
 * the last population and the best individual as of the last complete checkpoint, and the final result once the
 * run is complete. It takes no lock and writes nothing, so it can follow a run that another process (a CLI
 * {@code evolve}) is writing: every file it reads is replaced atomically, so it sees a whole checkpoint, never
 * half of one. Immutable; to follow a run, read a new snapshot from time to time.
 */
public final class RunView {

    private final Path dir;
    private final RunConfig config;
    private final EvolutionState state; // null: no generation completed yet
    private final String datasetDigest;
    private final boolean complete;

    private RunView(Path dir, RunConfig config, EvolutionState state, String datasetDigest, boolean complete) {
        this.dir = dir;
        this.config = config;
        this.state = state;
        this.datasetDigest = datasetDigest;
        this.complete = complete;
    }

    /**
     * Reads the run in {@code dir}. Refuses (one-line {@link InputFileException}) a directory without
     * {@code config.json}, and a checkpoint that is damaged or was written for another configuration (which can
     * also mean the run was just restarted with {@code --force}: read again).
     */
    public static RunView read(Path dir) {
        if (!Files.isRegularFile(dir.resolve(EvolutionRun.CONFIG))) {
            throw new InputFileException(dir, "is not a run directory (it has no " + EvolutionRun.CONFIG + ")");
        }
        RunConfig config = ConfigReader.read(dir.resolve(EvolutionRun.CONFIG));
        JsonNode root = EvolutionRun.readCheckpoint(dir, Sha256.of(ConfigWriter.toJsonString(config)));
        if (root == null) {
            return new RunView(dir, config, null, null, false);
        }
        GenomeLayout layout = EvolutionRun.genomeLayout(config);
        EvolutionState state = CheckpointJson.fromJson(root, layout, dir.resolve(EvolutionRun.CHECKPOINT));
        boolean complete = state.generation() + 1 >= config.evolution().generations()
                && Files.exists(dir.resolve(EvolutionRun.SUMMARY)) && Files.exists(dir.resolve(EvolutionRun.BEST_NET));
        return new RunView(dir, config, state, CheckpointJson.datasetDigest(root), complete);
    }

    public Path directory() {
        return dir;
    }

    public RunConfig config() {
        return config;
    }

    /** Generations completed so far (0 before the first checkpoint). */
    public int completedGenerations() {
        return state == null ? 0 : state.generation() + 1;
    }

    /** Statistics of every completed generation, in order. */
    public List<GenerationStats> history() {
        return state == null ? List.of() : state.history();
    }

    /** The last completed generation with its members, if any. */
    public Optional<Generation> lastGeneration() {
        return state == null ? Optional.empty() : Optional.of(state.lastGeneration());
    }

    /**
     * The fittest individual of the run so far, if any generation completed. Its index is its position in the last
     * generation when it is there (the last generation found it, or elitism kept it), otherwise -1.
     */
    public Optional<Member> best() {
        if (state == null) {
            return Optional.empty();
        }
        return Optional.of(Member.of(state.population().indexOf(state.best()), state.best()));
    }

    /** The generation {@link #best()} was evaluated in (-1 before the first checkpoint). */
    public int bestGeneration() {
        return state == null ? -1 : state.bestGeneration();
    }

    /** The checkpointed state itself (immutable), if any generation completed. */
    public Optional<EvolutionState> state() {
        return Optional.ofNullable(state);
    }

    /** Whether the run has written its final results. */
    public boolean isComplete() {
        return complete;
    }

    /**
     * The final result, when the run is complete: recomputed from the last checkpoint and {@code dataset.csv}
     * (which must be the checkpoint's dataset) exactly as the run computed it, with the thread count its
     * {@code summary.json} records.
     */
    public Optional<EvolutionResult> result() {
        if (!complete) {
            return Optional.empty();
        }
        RunDataset.Loaded d = RunDataset.load(dir, config, datasetDigest, false);
        int threads = ResultJson.threads(Json.readTree(dir.resolve(EvolutionRun.SUMMARY)));
        GenomeLayout layout = EvolutionRun.genomeLayout(config);
        return Optional.of(EvolutionRun.result(config, d.data(), state, threads,
                GeneticAlgorithm.mutationRate(config.evolution(), layout.length()), layout.length(), true));
    }
}
