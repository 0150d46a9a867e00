package org.evojoint.training;

import java.util.Arrays;

/**
 * The RPROP update rule, one instance per parameter vector being trained. It holds the per-parameter step
 * sizes, previous gradients and previous weight changes; the variant and its constants come from the
 * instance's own {@link RpropSettings}.
 *
 * <p>For each parameter, with {@code g} the current gradient and {@code g'} the previous one:
 * <ul>
 *   <li>{@code g g' > 0}: step {@code = min(step * etaPlus, maxStep)}, then move by {@code -sign(g) step};</li>
 *   <li>{@code g g' < 0}: step {@code = max(step * etaMinus, minStep)}; Rprop+ reverts the previous move,
 *       iRprop+ reverts it only if the error rose; Rprop+, iRprop+ and iRprop- then forget {@code g} (no move
 *       this epoch, no adaptation next epoch); Rprop- moves by {@code -sign(g) step};</li>
 *   <li>{@code g g' = 0}: move by {@code -sign(g) step}.</li>
 * </ul>
 */
public final class Rprop {

    private final RpropSettings s;
    private final double[] step, prevGrad, prevDelta;
    private double prevError = Double.POSITIVE_INFINITY;

    public Rprop(RpropSettings settings, int parameters) {
        this.s = settings;
        step = new double[parameters];
        prevGrad = new double[parameters];
        prevDelta = new double[parameters];
        Arrays.fill(step, settings.initialStep());
    }

    public RpropSettings settings() {
        return s;
    }

    /**
     * Updates {@code w} (modified) from the gradient {@code g} (not modified) computed at {@code w}, where the
     * error was {@code error}.
     */
    public void update(double[] w, double[] g, double error) {
        RpropVariant v = s.variant();
        boolean errorRose = error > prevError;
        double up = s.etaPlus(), down = s.etaMinus(), min = s.minStep(), max = s.maxStep();
        for (int i = 0; i < w.length; i++) {
            double gi = g[i];
            double sign = prevGrad[i] * gi;
            if (sign > 0) {
                step[i] = Math.min(step[i] * up, max);
                double d = -Math.signum(gi) * step[i];
                w[i] += d;
                prevDelta[i] = d;
                prevGrad[i] = gi;
            } else if (sign < 0) {
                step[i] = Math.max(step[i] * down, min);
                switch (v) {
                    case RPROP_PLUS:
                        w[i] -= prevDelta[i];
                        prevDelta[i] = 0;
                        prevGrad[i] = 0;
                        break;
                    case IRPROP_PLUS:
                        if (errorRose) {
                            w[i] -= prevDelta[i];
                        }
                        prevDelta[i] = 0;
                        prevGrad[i] = 0;
                        break;
                    case IRPROP_MINUS:
                        prevDelta[i] = 0;
                        prevGrad[i] = 0;
                        break;
                    default: { // RPROP_MINUS
                        double d = -Math.signum(gi) * step[i];
                        w[i] += d;
                        prevDelta[i] = d;
                        prevGrad[i] = gi;
                    }
                }
            } else {
                double d = -Math.signum(gi) * step[i];
                w[i] += d;
                prevDelta[i] = d;
                prevGrad[i] = gi;
            }
        }
        prevError = error;
    }

    /** A copy of the current step sizes. */
    public double[] steps() {
        return step.clone();
    }
}
