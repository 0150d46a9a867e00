package org.evojoint.gui.run;

import java.util.Locale;

/**
 * How far a run is, as a fraction and in words. While a run is active, the generation being evaluated counts by
 * its individuals evaluated ("generation 3 of 5: 7 of 20 individuals trained"); otherwise (a run ended, or one
 * read from disk, whose generation in progress is not written) only completed generations count ("4 of 5
 * generations completed").
 *
 * @param fraction 0 to 1
 * @param words    the progress in words; empty when the run's length is not known yet
 */
record RunProgress(double fraction, String words) {

    /**
     * The progress of a run of {@code total} generations, {@code completed} of them done, evaluating generation
     * {@code generation} (0-based, -1 before the first starts) of which {@code done} of {@code population}
     * individuals are evaluated.
     */
    static RunProgress of(boolean active, int generation, int completed, int total, int done, int population) {
        if (total <= 0) {
            return new RunProgress(0, "");
        }
        if (active && generation >= 0 && completed < total) {
            int n = Math.max(1, population);
            int d = Math.min(done, n);
            int g = Math.max(generation, completed);
            return new RunProgress(Math.min(1, (g + (double) d / n) / total), String.format(Locale.ROOT,
                    "generation %d of %d: %d of %d individuals trained", g + 1, total, d, n));
        }
        return new RunProgress(Math.min(1, (double) completed / total),
                String.format(Locale.ROOT, "%d of %d generations completed", completed, total));
    }

    /**
     * The seconds left of a run of {@code total} generations with {@code completed} done, at
     * {@code secondsPerGeneration} each: the generations not started, and the part of generation
     * {@code evaluating} (0-based) that its {@code done} of {@code population} individuals evaluated leave.
     */
    static double secondsLeft(int total, int completed, int evaluating, int done, int population,
                              double secondsPerGeneration) {
        double left = total - completed;
        if (evaluating == completed && population > 0) { // the generation after the completed ones is under way
            left -= Math.min(done, population) / (double) population;
        }
        return Math.max(0, left) * secondsPerGeneration;
    }

    /** "about 1 h 02 min left", "about 3 min 05 s left", "about 12 s left": a time left, to the second. */
    static String eta(double seconds) {
        long s = Math.max(0, Math.round(seconds));
        String t;
        if (s >= 3600) {
            t = String.format(Locale.ROOT, "%d h %02d min", s / 3600, s % 3600 / 60);
        } else if (s >= 60) {
            t = String.format(Locale.ROOT, "%d min %02d s", s / 60, s % 60);
        } else {
            t = s + " s";
        }
        return "about " + t + " left";
    }
}
