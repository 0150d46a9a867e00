package org.evojoint.config;

import static org.evojoint.io.Checks.intIn;
import static org.evojoint.io.Checks.numberIn;
import static org.evojoint.io.Checks.present;

import java.util.Optional;

import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.Trainer;
import org.evojoint.training.WeightInit;

/**
 * The {@code training} section: RPROP, stopping and weight initialisation. Documented in
 * {@code docs/evolution.md}. Immutable; the values validate themselves (messages name the {@code training} key),
 * and {@link #toBuilder()} changes single keys.
 *
 * @param rprop       variant and constants (the initial step is the paper's "learning rate")
 * @param maxEpochs   the epoch limit (Table I: 500), in [1, 10^7]; with evolved epochs, the gene's upper bound
 * @param stopError   training stops once the stopping measure is at or below this (Table I: 0.001), in [0, 1e300]
 * @param stopMeasure which training error is compared with {@code stopError}
 * @param weightInit  how initial weights are drawn, within {@code initRange}
 * @param initRange   the initialisation range, in [0, 1000]
 * @param hidden      hidden nodes of the fixed layered topology that {@code evojoint train} uses by default, in
 *                    [0, 1000]
 * @param deadZone    how the trained network's dead zone is calibrated ({@code training.deadZone}); empty (the
 *                    default) for none
 */
public record TrainingConfig(RpropSettings rprop, int maxEpochs, double stopError, StopMeasure stopMeasure,
                             WeightInit weightInit, double initRange, int hidden, Optional<DeadZoneSpec> deadZone) {

    /** The largest {@code maxEpochs} accepted. */
    public static final int MAX_EPOCHS = 10_000_000;

    public static final TrainingConfig DEFAULT = new TrainingConfig(
            RpropSettings.DEFAULT, 500, 0.001, StopMeasure.SSE,
            WeightInit.UNIFORM, 0.1, 20);

    public TrainingConfig {
        present("training", rprop);
        intIn("training.maxEpochs", maxEpochs, 1, MAX_EPOCHS);
        numberIn("training.stopError", stopError, 0, 1e300);
        present("training.stopMeasure", stopMeasure);
        present("training.weightInit", weightInit);
        numberIn("training.initRange", initRange, 0, 1e3);
        intIn("training.hidden", hidden, 0, 1000);
        present("training.deadZone", deadZone);
    }

    /** A configuration without a dead zone. */
    public TrainingConfig(RpropSettings rprop, int maxEpochs, double stopError, StopMeasure stopMeasure,
                          WeightInit weightInit, double initRange, int hidden) {
        this(rprop, maxEpochs, stopError, stopMeasure, weightInit, initRange, hidden, Optional.empty());
    }

    public Trainer trainer() {
        return new Trainer(rprop, stopError, stopMeasure);
    }

    /** A builder starting from these values. */
    public Builder toBuilder() {
        return new Builder(this);
    }

    /** A builder starting from {@link #DEFAULT}. */
    public static Builder builder() {
        return new Builder(DEFAULT);
    }

    /** Changes keys of a {@link TrainingConfig} one at a time; {@link #build()} validates the result. */
    public static final class Builder {
        private RpropVariant algorithm;
        private double etaPlus, etaMinus, initialStep, minStep, maxStep;
        private int maxEpochs;
        private double stopError;
        private StopMeasure stopMeasure;
        private WeightInit weightInit;
        private double initRange;
        private int hidden;
        private Optional<DeadZoneSpec> deadZone;

        private Builder(TrainingConfig c) {
            rprop(c.rprop);
            maxEpochs = c.maxEpochs;
            stopError = c.stopError;
            stopMeasure = c.stopMeasure;
            weightInit = c.weightInit;
            initRange = c.initRange;
            hidden = c.hidden;
            deadZone = c.deadZone;
        }

        /** Every RPROP key at once. */
        public Builder rprop(RpropSettings r) {
            algorithm = r.variant();
            etaPlus = r.etaPlus();
            etaMinus = r.etaMinus();
            initialStep = r.initialStep();
            minStep = r.minStep();
            maxStep = r.maxStep();
            return this;
        }

        public Builder algorithm(RpropVariant v) {
            algorithm = v;
            return this;
        }

        public Builder etaPlus(double v) {
            etaPlus = v;
            return this;
        }

        public Builder etaMinus(double v) {
            etaMinus = v;
            return this;
        }

        public Builder initialStep(double v) {
            initialStep = v;
            return this;
        }

        public Builder minStep(double v) {
            minStep = v;
            return this;
        }

        public Builder maxStep(double v) {
            maxStep = v;
            return this;
        }

        public Builder maxEpochs(int v) {
            maxEpochs = v;
            return this;
        }

        public Builder stopError(double v) {
            stopError = v;
            return this;
        }

        public Builder stopMeasure(StopMeasure v) {
            stopMeasure = v;
            return this;
        }

        public Builder weightInit(WeightInit v) {
            weightInit = v;
            return this;
        }

        public Builder initRange(double v) {
            initRange = v;
            return this;
        }

        public Builder hidden(int v) {
            hidden = v;
            return this;
        }

        public Builder deadZone(Optional<DeadZoneSpec> v) {
            deadZone = v;
            return this;
        }

        public TrainingConfig build() {
            return new TrainingConfig(new RpropSettings(algorithm, etaPlus, etaMinus, initialStep, minStep, maxStep),
                    maxEpochs, stopError, stopMeasure, weightInit, initRange, hidden, deadZone);
        }
    }
}
