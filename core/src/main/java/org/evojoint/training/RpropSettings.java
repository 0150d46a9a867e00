package org.evojoint.training;

/**
 * RPROP's parameters; immutable, and owned by each trainer (never shared global state).
 *
 * @param variant     which RPROP
 * @param etaPlus     step growth factor after agreeing gradient signs (&gt; 1)
 * @param etaMinus    step shrink factor after a sign change (in (0, 1))
 * @param initialStep every parameter's first step (the paper's "learning rate")
 * @param minStep     lower bound of a step
 * @param maxStep     upper bound of a step
 */
public record RpropSettings(RpropVariant variant, double etaPlus, double etaMinus, double initialStep,
                            double minStep, double maxStep) {

    /** Table I and the literature's defaults: iRprop+ (Igel and Huesken's best), 1.2, 0.5, 0.1, 1e-6, 50. */
    public static final RpropSettings DEFAULT = new RpropSettings(RpropVariant.IRPROP_PLUS, 1.2, 0.5, 0.1, 1e-6, 50);

    public RpropSettings {
        if (!(etaPlus > 1) || !(etaMinus > 0 && etaMinus < 1)) {
            throw new IllegalArgumentException("RPROP needs etaPlus > 1 and 0 < etaMinus < 1");
        }
        if (!(minStep > 0 && minStep <= initialStep && initialStep <= maxStep && Double.isFinite(maxStep))) {
            throw new IllegalArgumentException("RPROP needs 0 < minStep <= initialStep <= maxStep");
        }
    }

    public RpropSettings withVariant(RpropVariant v) {
        return new RpropSettings(v, etaPlus, etaMinus, initialStep, minStep, maxStep);
    }

    public RpropSettings withInitialStep(double step) {
        return new RpropSettings(variant, etaPlus, etaMinus, step, Math.min(minStep, step), Math.max(maxStep, step));
    }
}
