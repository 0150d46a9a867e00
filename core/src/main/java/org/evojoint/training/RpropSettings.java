package org.evojoint.training;

import static org.evojoint.io.Checks.numberIn;
import static org.evojoint.io.Checks.present;
import static org.evojoint.io.Checks.require;

import org.evojoint.io.InvalidValueException;

/**
 * RPROP's parameters; immutable, and owned by each trainer (never shared global state). They validate themselves
 * with the messages of the configuration's {@code training} keys, whether read from a file or built in code.
 *
 * @param variant     which RPROP
 * @param etaPlus     step growth factor after agreeing gradient signs, in (1, 100]
 * @param etaMinus    step shrink factor after a sign change, in (0, 1)
 * @param initialStep every parameter's first step (the paper's "learning rate"), in [1e-12, 1e6]
 * @param minStep     lower bound of a step, in [1e-300, 1e6] and at most {@code initialStep}
 * @param maxStep     upper bound of a step, in [1e-12, 1e6] and at least {@code initialStep}
 * @throws InvalidValueException naming the {@code training} key of the first value out of range
 */
public record RpropSettings(RpropVariant variant, double etaPlus, double etaMinus, double initialStep,
                            double minStep, double maxStep) {

    /** Table I and the literature's defaults: iRprop+ (Igel and Huesken's best), 1.2, 0.5, 0.1, 1e-6, 50. */
    public static final RpropSettings DEFAULT = new RpropSettings(RpropVariant.IRPROP_PLUS, 1.2, 0.5, 0.1, 1e-6, 50);

    public RpropSettings {
        present("training.algorithm", variant);
        numberIn("training.etaPlus", etaPlus, 1, 100);
        require(etaPlus != 1, "training.etaPlus", "must be greater than 1");
        numberIn("training.etaMinus", etaMinus, 0, 1);
        require(etaMinus != 0 && etaMinus != 1, "training.etaMinus", "must be strictly between 0 and 1");
        numberIn("training.initialStep", initialStep, 1e-12, 1e6);
        numberIn("training.minStep", minStep, 1e-300, 1e6);
        numberIn("training.maxStep", maxStep, 1e-12, 1e6);
        require(minStep <= initialStep, "training.minStep",
                "must not exceed training.initialStep (" + initialStep + ")");
        require(maxStep >= initialStep, "training.maxStep",
                "must not be below training.initialStep (" + initialStep + ")");
    }

    public RpropSettings withVariant(RpropVariant v) {
        return new RpropSettings(v, etaPlus, etaMinus, initialStep, minStep, maxStep);
    }

    /** These settings with another initial step, the step bounds widened to include it if needed. */
    public RpropSettings withInitialStep(double step) {
        return new RpropSettings(variant, etaPlus, etaMinus, step, Math.min(minStep, step), Math.max(maxStep, step));
    }
}
