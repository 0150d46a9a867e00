package org.evojoint.gui.run;

import org.evojoint.evolution.GenerationStats;

/**
 * One generation's point in every chart of the run view: fitness (best and mean), the best individual's
 * validation MSE (drawn on a log scale), and the size of the best and of the mean individual.
 */
public record GenerationPoint(int generation, double bestFitness, double meanFitness, double bestValidationMse,
                              int bestHidden, int bestLinks, double meanHidden, double meanLinks) {

    public GenerationPoint {
        if (generation < 0) {
            throw new IllegalArgumentException("a generation number is >= 0, not " + generation);
        }
    }

    /** The point of a completed generation. */
    public static GenerationPoint of(GenerationStats s) {
        return new GenerationPoint(s.generation(), s.bestFitness(), s.meanFitness(), s.bestMse(), s.bestHidden(),
                s.bestLinks(), s.meanHidden(), s.meanLinks());
    }
}
