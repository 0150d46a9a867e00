package org.evojoint.experiment;

import java.nio.file.Path;

import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.Json;

/**
 * The listener an {@link EvolutionRun} puts between the engine and its caller's listener: it writes the
 * checkpoint and {@code generations.csv} after every generation, before the caller hears of it (so a caller that
 * reacts, or crashes, finds the generation on disk), and forwards every call.
 */
final class Checkpointing implements EvolutionListener {

    private final Path dir;
    private final String configDigest, datasetDigest;
    private final EvolutionListener next;

    Checkpointing(Path dir, String configDigest, String datasetDigest, EvolutionListener next) {
        this.dir = dir;
        this.configDigest = configDigest;
        this.datasetDigest = datasetDigest;
        this.next = next;
    }

    @Override
    public void generationStarted(int generation, int generations) {
        next.generationStarted(generation, generations);
    }

    @Override
    public void trainingEpoch(int generation, int index, int epoch, double sse) {
        next.trainingEpoch(generation, index, epoch, sse);
    }

    @Override
    public void individualEvaluated(int generation, int done, int total) {
        next.individualEvaluated(generation, done, total);
    }

    @Override
    public void generationCompleted(Generation generation, EvolutionState state) {
        AtomicFiles.writeString(dir.resolve(EvolutionRun.CHECKPOINT),
                Json.write(CheckpointJson.toJson(state, configDigest, datasetDigest)));
        GenerationsCsv.write(dir.resolve(EvolutionRun.GENERATIONS), state.history());
        next.generationCompleted(generation, state);
    }

    @Override
    public void paused(int generation) {
        next.paused(generation);
    }

    @Override
    public void resumed(int generation) {
        next.resumed(generation);
    }

    @Override
    public void stopped(int lastCompleted) {
        next.stopped(lastCompleted);
    }
}
