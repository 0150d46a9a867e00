package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;

import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.GenerationStats;

/**
 * The evolution progress display on stderr: on a terminal, one line redrawn in place
 * ({@code gen 12/50 [=====>    ] best F 0.61234 | 0:12 elapsed, ETA 0:38}); otherwise one line per generation,
 * so logs stay readable.
 */
final class Progress implements EvolutionListener {

    private static final int WIDTH = 24;

    private final PrintWriter err;
    private final boolean terminal;
    private final long startNanos = System.nanoTime();
    private int generations = 1;
    private int firstGeneration = -1;
    private volatile int generation;
    private volatile double bestEver = Double.NaN;

    Progress(PrintWriter err, boolean terminal) {
        this.err = err;
        this.terminal = terminal;
    }

    static boolean stderrIsTerminal() {
        return System.console() != null && System.getenv("TERM") != null && !"dumb".equals(System.getenv("TERM"));
    }

    @Override
    public void generationStarted(int g, int total) {
        generation = g;
        generations = total;
        if (firstGeneration < 0) {
            firstGeneration = g;
        }
        if (terminal) {
            draw(g, 0, 1);
        }
    }

    @Override
    public synchronized void individualEvaluated(int g, int done, int total) {
        if (terminal) {
            draw(g, done, total);
        }
    }

    @Override
    public synchronized void generationCompleted(Generation g, EvolutionState state) {
        GenerationStats s = g.stats();
        bestEver = s.bestEverFitness();
        if (terminal) {
            draw(s.generation() + 1, 0, 1);
            return;
        }
        err.printf(Locale.ROOT, "gen %d/%d  best F %.5f  mean F %.5f  best MSE %.3e  hidden %d  links %d  epochs %d"
                        + "  %.1fs  (%s elapsed, ETA %s)%n", s.generation() + 1, generations, s.bestFitness(),
                s.meanFitness(), s.bestMse(), s.bestHidden(), s.bestLinks(), s.bestEpochs(), s.seconds(),
                clock(elapsed()), clock(eta(s.generation() + 1, 0, 1)));
        err.flush();
    }

    /** Ends the redrawn line. */
    void finish() {
        if (terminal) {
            err.println();
            err.flush();
        }
    }

    private void draw(int completedGenerations, int done, int total) {
        double fraction = Math.min(1, (completedGenerations + (double) done / total) / generations);
        int filled = (int) Math.round(fraction * WIDTH);
        StringBuilder bar = new StringBuilder(WIDTH);
        for (int i = 0; i < WIDTH; i++) {
            bar.append(i < filled ? '=' : i == filled ? '>' : ' ');
        }
        String best = Double.isNaN(bestEver) ? "   -   " : String.format(Locale.ROOT, "%.5f", bestEver);
        err.printf(Locale.ROOT, "\rgen %d/%d [%s] best F %s | %s elapsed, ETA %s   ",
                Math.min(generations, generation + 1), generations, bar, best, clock(elapsed()),
                clock(eta(completedGenerations, done, total)));
        err.flush();
    }

    private double elapsed() {
        return (System.nanoTime() - startNanos) / 1e9;
    }

    /** Remaining time, extrapolated from this session's rate. */
    private double eta(int completedGenerations, int done, int total) {
        double doneHere = completedGenerations - Math.max(0, firstGeneration) + (double) done / total;
        if (doneHere <= 0) {
            return Double.NaN;
        }
        double remaining = generations - completedGenerations - (double) done / total;
        return Math.max(0, remaining) * elapsed() / doneHere;
    }

    static String clock(double seconds) {
        if (Double.isNaN(seconds)) {
            return "-:--";
        }
        long s = Math.round(seconds);
        return s >= 3600 ? String.format(Locale.ROOT, "%d:%02d:%02d", s / 3600, s / 60 % 60, s % 60)
                : String.format(Locale.ROOT, "%d:%02d", s / 60, s % 60);
    }
}
