package org.evojoint.network;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;

/**
 * The polynomial exponential and the activations built on it: their accuracy against {@link StrictMath} over the
 * clamp range (relative error below 2.5e-14, against 3e-13 for the earlier ten-squaring exponential), their exact
 * values at zero, and their behaviour at the clamps, on overflow, at infinities and for NaN.
 */
class ActivationExpTest {

    private static final double EXP_BOUND = 2.5e-14;

    private static double relativeError(double got, double want) {
        return Math.abs(got - want) / Math.abs(want);
    }

    @Test
    void expIsAccurateOverTheClampRange() {
        Rng rng = Rng.seeded(21);
        double worst = 0;
        for (int i = 0; i <= 2_000_000; i++) {
            double x = i < 1_000_000 ? -40 + 80 * rng.nextDouble() : -40 + 80.0 * (i - 1_000_000) / 1_000_000;
            worst = Math.max(worst, relativeError(Activation.exp(x), StrictMath.exp(x)));
        }
        assertThat(worst).isLessThan(EXP_BOUND);
        // the earlier exponential's bound, and far from the accuracy of the platform's (a real test of the error)
        assertThat(worst).isGreaterThan(1e-15);
    }

    @Test
    void onePlusExpIsOnePlusTheExponential() {
        Rng rng = Rng.seeded(22);
        for (int i = 0; i < 100_000; i++) {
            double x = -40 + 80 * rng.nextDouble();
            assertThat(relativeError(Activation.onePlusExp(x), 1 + StrictMath.exp(x))).as("x = %s", x)
                    .isLessThan(EXP_BOUND);
        }
    }

    @Test
    void logisticAndTanhAreAccurate() {
        Rng rng = Rng.seeded(23);
        for (int i = 0; i < 1_000_000; i++) {
            double x = -40 + 80 * rng.nextDouble();
            assertThat(relativeError(Activation.logistic(x), 1 / (1 + StrictMath.exp(-x)))).as("logistic(%s)", x)
                    .isLessThan(EXP_BOUND);
            double t = x / 2;
            assertThat(Math.abs(Activation.tanh(t) - StrictMath.tanh(t))).as("tanh(%s)", t).isLessThan(1e-14);
        }
    }

    @Test
    void zeroAndTinyInputsGiveExactValues() {
        for (double x : new double[] {0.0, -0.0, Double.MIN_VALUE, -Double.MIN_VALUE, Double.MIN_NORMAL, 1e-300,
                -1e-300, 1e-160}) {
            assertThat(Activation.exp(x)).as("exp(%s)", x).isEqualTo(1.0);
            assertThat(Activation.onePlusExp(x)).as("1 + exp(%s)", x).isEqualTo(2.0);
            assertThat(Activation.logistic(x)).as("logistic(%s)", x).isEqualTo(0.5);
            assertThat(Activation.tanh(x)).as("tanh(%s)", x).isEqualTo(0.0);
        }
    }

    @Test
    void theClampsGiveTheLimitsBeyondThem() {
        double atLogisticClamp = Activation.logistic(Activation.LOGISTIC_CLAMP);
        double atTanhClamp = Activation.tanh(-Activation.TANH_CLAMP);
        assertThat(atLogisticClamp).isEqualTo(1.0);
        assertThat(atTanhClamp).isEqualTo(-1.0);
        for (double x : new double[] {40.0, Math.nextUp(40.0), 41, 100, 1000, 1e308, Double.MAX_VALUE,
                Double.POSITIVE_INFINITY}) {
            assertThat(Activation.logistic(x)).as("logistic(%s)", x).isEqualTo(atLogisticClamp);
            assertThat(Activation.tanh(-x / 2)).as("tanh(%s)", -x / 2).isEqualTo(atTanhClamp);
        }
    }

    @Test
    void onTheOtherSideTheExponentialOverflowsToTheLimits() {
        for (double x : new double[] {-860, -1000, -1e154, -1e308, -Double.MAX_VALUE, Double.NEGATIVE_INFINITY}) {
            assertThat(Activation.logistic(x)).as("logistic(%s)", x).isEqualTo(0.0);
            assertThat(Activation.tanh(-x / 2)).as("tanh(%s)", -x / 2).isEqualTo(1.0);
        }
        assertThat(Activation.exp(860)).isEqualTo(Double.POSITIVE_INFINITY);
        assertThat(Activation.exp(Double.POSITIVE_INFINITY)).isEqualTo(Double.POSITIVE_INFINITY);
        // before it overflows, the logistic stays positive and below its value at the clamp: outputs that move a sum
        // by less than 4.3e-18 times the link's weight
        for (double x = -858; x <= -40; x += 0.5) {
            assertThat(Activation.logistic(x)).as("logistic(%s)", x).isPositive().isLessThanOrEqualTo(4.3e-18);
        }
    }

    @Test
    void nanGivesNan() {
        for (double nan : new double[] {Double.NaN, -Double.NaN}) {
            assertThat(Activation.exp(nan)).isNaN();
            assertThat(Activation.logistic(nan)).isNaN();
            assertThat(Activation.tanh(nan)).isNaN();
        }
    }

    @Test
    void theActivationsAreMonotoneAndWithinTheirRanges() {
        double prevLogistic = 0, prevTanh = -1;
        for (int i = -2_000_000; i <= 2_000_000; i++) {
            double x = i * 5e-4; // -1000 to 1000
            double l = Activation.logistic(x), t = Activation.tanh(x);
            assertThat(l).as("logistic(%s)", x).isGreaterThanOrEqualTo(prevLogistic).isBetween(0.0, 1.0);
            assertThat(t).as("tanh(%s)", x).isGreaterThanOrEqualTo(prevTanh).isBetween(-1.0, 1.0);
            prevLogistic = l;
            prevTanh = t;
        }
    }
}
