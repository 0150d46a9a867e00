package org.evojoint.config;

import org.evojoint.training.RpropSettings;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.Trainer;

/**
 * The {@code training} section: RPROP, stopping and weight initialisation. Documented in
 * {@code docs/evolution.md}.
 *
 * @param rprop       variant and constants (the initial step is the paper's "learning rate")
 * @param maxEpochs   the epoch limit (Table I: 500); with evolved epochs, the gene's upper bound
 * @param stopError   training stops once the stopping measure is at or below this (Table I: 0.001)
 * @param stopMeasure which training error is compared with {@code stopError}
 * @param weightInit  {@code uniform} (in {@code [-initRange, initRange]}) or {@code fan-in} (uniform in
 *                    {@code [-r, r]}, {@code r = initRange / sqrt(fan-in + 1)} per node)
 * @param initRange   the initialisation range
 * @param hidden      hidden nodes of the fixed layered topology that {@code evojoint train} uses by default
 */
public record TrainingConfig(RpropSettings rprop, int maxEpochs, double stopError, StopMeasure stopMeasure,
                             String weightInit, double initRange, int hidden) {

    public static final TrainingConfig DEFAULT = new TrainingConfig(
            RpropSettings.DEFAULT, 500, 0.001, StopMeasure.SSE,
            "uniform", 0.1, 20);

    public Trainer trainer() {
        return new Trainer(rprop, stopError, stopMeasure);
    }
}
