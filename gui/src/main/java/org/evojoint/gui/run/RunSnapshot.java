package org.evojoint.gui.run;

import java.nio.file.Path;
import java.util.List;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.experiment.RunView;

/**
 * What the run view shows of a run directory read from disk (by the CLI or by another window): its configuration,
 * one chart point per completed generation, the last generation with its table rows, and whether the run is
 * complete. Made on the background thread (the reading and sorting), applied on the UI thread. Immutable.
 *
 * @param config     the run's configuration
 * @param points     one point per completed generation, in order
 * @param last       the last completed generation, or null before the first
 * @param rows       its rows, fittest first (empty before the first generation)
 * @param seconds    wall time of each completed generation, in order (for the time left)
 * @param complete   whether the run has written its final results
 */
record RunSnapshot(RunConfig config, List<GenerationPoint> points, Generation last, List<MemberRow> rows,
                   List<Double> seconds, boolean complete) {

    RunSnapshot {
        points = List.copyOf(points);
        rows = List.copyOf(rows);
        seconds = List.copyOf(seconds);
    }

    /** Reads {@code dir} (see {@link RunView#read}): throws the one-line input errors it throws. */
    static RunSnapshot read(Path dir) {
        RunView view = RunView.read(dir);
        List<GenerationStats> history = view.history();
        Generation last = view.lastGeneration().orElse(null);
        return new RunSnapshot(view.config(), history.stream().map(GenerationPoint::of).toList(), last,
                last == null ? List.of() : MemberRow.of(last), history.stream().map(GenerationStats::seconds).toList(),
                view.isComplete());
    }

    /** Generations completed. */
    int completedGenerations() {
        return points.size();
    }
}
