package org.evojoint.evolution;

import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.PatternSet;
import org.evojoint.genome.GenomeLayout;

/**
 * What is being evolved: the genome layout, the patterns that train the weights and those that score fitness,
 * how networks are trained, and the fitness function.
 */
public record EvolutionProblem(GenomeLayout layout, PatternSet training, PatternSet validation,
                               TrainingConfig trainingConfig, Fitness fitness) {

    public EvolutionProblem {
        if (training.isEmpty()) {
            throw new IllegalArgumentException("evolution needs training patterns");
        }
        if (validation.isEmpty()) {
            throw new IllegalArgumentException("evolution needs validation patterns: they score the fitness");
        }
    }
}
