package org.evojoint.evolution;

import org.evojoint.config.TrainingConfig;
import org.evojoint.dataset.PatternSet;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.InvalidValueException;

/**
 * What is being evolved: the genome layout, the patterns that train the weights and those that score fitness,
 * how networks are trained, and the fitness function.
 */
public record EvolutionProblem(GenomeLayout layout, PatternSet training, PatternSet validation,
                               TrainingConfig trainingConfig, Fitness fitness) {

    public EvolutionProblem {
        // the configuration allows empty splits that evolution cannot use: bad input, named by its key
        if (training.isEmpty()) {
            throw new InvalidValueException("dataset.train", "evolution needs training patterns, got none");
        }
        if (validation.isEmpty()) {
            throw new InvalidValueException("dataset.validation",
                    "evolution needs validation patterns (they score the fitness), got none");
        }
    }
}
