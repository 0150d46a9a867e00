package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;

import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepCell;
import org.evojoint.sweep.SweepListener;

/**
 * The sweep's one progress display on stderr: on a terminal one line redrawn in place
 * ({@code cells 3/12 | cell 0003 gen 4/10 | 1:02 elapsed, ETA 3:10}, with the cell's labels after its id when the
 * sweep labels its values: {@code cell 0003 joint=p04-convex-5v-Z-off gen 4/10}); otherwise one line per cell and
 * per generation. The ETA extrapolates this session's generations per second over the generations left.
 */
final class SweepProgress implements SweepListener {

    private final PrintWriter err;
    private final boolean terminal;
    private final Sweep sweep;
    private final long startNanos = System.nanoTime();
    private int total, done;
    private long generations, doneGenerations, sessionGenerations;
    private volatile String cell = "-", cellLabels = "";
    private volatile int generation, cellGenerations = 1;

    SweepProgress(PrintWriter err, boolean terminal, Sweep sweep) {
        this.err = err;
        this.terminal = terminal;
        this.sweep = sweep;
    }

    @Override
    public synchronized void started(int cells, int complete, long gens, long doneGens) {
        total = cells;
        done = complete;
        generations = gens;
        doneGenerations = doneGens;
        if (complete > 0) {
            err.printf(Locale.ROOT, "sweep: %d of %d cells already complete%n", complete, cells);
            err.flush();
        }
    }

    @Override
    public synchronized void cellStarted(SweepCell c, int fromGeneration) {
        cell = c.id();
        String labels = sweep.labels(c);
        cellLabels = labels.isEmpty() ? "" : " " + labels;
        generation = fromGeneration;
        cellGenerations = c.config().evolution().generations();
        doneGenerations += fromGeneration;
        if (!terminal) {
            err.printf(Locale.ROOT, "cell %s (%d/%d): %s, repeat %d%s%n", c.id(), done + 1, total, sweep.describe(c),
                    c.repeat(), fromGeneration > 0 ? ", continuing at generation " + (fromGeneration + 1) : "");
            err.flush();
        } else {
            draw();
        }
    }

    @Override
    public synchronized void generationCompleted(Generation g, EvolutionState state) {
        generation = g.stats().generation() + 1;
        sessionGenerations++;
        if (terminal) {
            draw();
        } else {
            err.printf(Locale.ROOT, "cell %s gen %d/%d  best F %.5f  (cells %d/%d, %s elapsed, ETA %s)%n", cell,
                    generation, cellGenerations, g.stats().bestFitness(), done, total, Progress.clock(elapsed()),
                    Progress.clock(eta()));
            err.flush();
        }
    }

    @Override
    public synchronized void cellCompleted(SweepCell c) {
        done++;
        if (terminal) {
            draw();
        }
    }

    /** Ends the redrawn line. */
    synchronized void finish() {
        if (terminal) {
            err.println();
            err.flush();
        }
    }

    private void draw() {
        err.printf(Locale.ROOT, "\rcells %d/%d | cell %s%s gen %d/%d | %s elapsed, ETA %s   ", done, total, cell,
                cellLabels, Math.min(generation, cellGenerations), cellGenerations, Progress.clock(elapsed()),
                Progress.clock(eta()));
        err.flush();
    }

    private double elapsed() {
        return (System.nanoTime() - startNanos) / 1e9;
    }

    private double eta() {
        if (sessionGenerations == 0) {
            return Double.NaN;
        }
        double left = Math.max(0, generations - doneGenerations - sessionGenerations);
        return left * elapsed() / sessionGenerations;
    }
}
