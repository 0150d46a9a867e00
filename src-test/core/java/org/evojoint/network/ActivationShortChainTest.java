package org.evojoint.network;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;

/**
 * The single-query activations with shorter dependency chains give the batch kernel's values bit for bit: over
 * the clamps, overflow of the exponential and of its powers of x, tiny and subnormal inputs, signed zeros,
 * infinities and NaNs of both signs, and a million random inputs.
 */
class ActivationShortChainTest {

    private static List<Double> inputs() {
        List<Double> xs = new ArrayList<>(List.of(0.0, -0.0, Double.MIN_VALUE, -Double.MIN_VALUE, Double.MIN_NORMAL,
                0x1p-1000, -0x1p-1000, Math.nextDown(0x1p-1000), 0x1p-1012, 1e-300, 40.0, Math.nextUp(40.0),
                Math.nextDown(40.0), -40.0, 20.0, -20.0, Math.nextUp(-20.0), Math.nextDown(-20.0), 354.0, -354.0,
                709.0, -709.0, 727.0, -727.0, 745.0, -745.0, 1e308, -1e308, Double.MAX_VALUE, -Double.MAX_VALUE,
                Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NaN, -Double.NaN,
                // where the exponential overflows (near 858.7 for the logistic, 429.3 for tanh), where x^2, x^4 and
                // x^8 overflow or become subnormal, and where tanh's doubled argument would
                858.6, 858.7, -858.6, -858.7, 429.3, 429.4, -429.3, 1e38, 1.4e77, 1.3e154, 1.35e154, -1.35e154,
                0x1p-511, 0x1p-537, 1e-160, -1e-160, 0x1p-1074 * 3, 4.5e307, 9e307, -9e307));
        Rng rng = Rng.seeded(11);
        for (int i = 0; i < 1_000_000; i++) {
            double scale = switch (i % 4) {
                case 0 -> 1;
                case 1 -> 10;
                case 2 -> 100;
                default -> Math.pow(10, 20 * rng.nextDouble() - 10);
            };
            xs.add((2 * rng.nextDouble() - 1) * scale);
        }
        return xs;
    }

    @Test
    void logisticShortChainEqualsTheLogisticBitForBit() {
        for (double x : inputs()) {
            assertThat(Double.doubleToRawLongBits(Activation.logisticShortChain(x))).as("logistic(%s)", x)
                    .isEqualTo(Double.doubleToRawLongBits(Activation.logistic(x)));
        }
    }

    @Test
    void tanhShortChainEqualsTheTanhBitForBit() {
        for (double x : inputs()) {
            assertThat(Double.doubleToRawLongBits(Activation.tanhShortChain(x))).as("tanh(%s)", x)
                    .isEqualTo(Double.doubleToRawLongBits(Activation.tanh(x)));
        }
    }
}
