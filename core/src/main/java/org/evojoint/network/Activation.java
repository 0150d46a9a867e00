package org.evojoint.network;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * The activation-function templates a node can use. A node computes
 * {@code activation(gain * (bias + sum of weight x source output))}; the gain is 1 unless activation-template
 * parameters are evolved (and it is folded into the weights when a net is exported).
 *
 * <p>The exponential is {@link #exp(double)}, a polynomial evaluation that HotSpot's C2 vectorises (it needs no
 * bit tricks); scalar and vectorised loops therefore give bit-for-bit the same results, and training, evaluation
 * and single queries agree exactly.
 */
public enum Activation implements Labeled {
    /** {@code 1 / (1 + e^-x)}. */
    LOGISTIC("logistic"),
    /** {@code tanh(x)}, computed as {@code 1 - 2 / (1 + e^2x)}. */
    TANH("tanh"),
    /** {@code x}. */
    IDENTITY("identity");

    /** Inputs above which the logistic is 1 to double precision (e^-40 = 4e-18). */
    static final double LOGISTIC_CLAMP = 40;
    /** Inputs below which tanh is -1 to double precision. */
    static final double TANH_CLAMP = 20;

    private final String label;

    Activation(String label) {
        this.label = label;
    }

    /** The name used in configuration and net files. */
    @Override
    public String label() {
        return label;
    }

    public static Activation fromLabel(String label) {
        return Labeled.fromLabel(Activation.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }

    /** The function's value at {@code x}. */
    public double apply(double x) {
        switch (this) {
            case LOGISTIC: return logistic(x);
            case TANH: return tanh(x);
            default: return x;
        }
    }

    /** The derivative, expressed through the function's value {@code y} (all three templates allow it). */
    public double derivativeAt(double y) {
        switch (this) {
            case LOGISTIC: return y * (1 - y);
            case TANH: return 1 - y * y;
            default: return 1;
        }
    }

    /**
     * {@code 1 / (1 + e^-x)}. Inputs above 40 are clamped to 40 (the result is 1 to double precision there), which
     * keeps {@link #exp}'s argument in its accurate range; below, the exponential overflows to infinity and the
     * result is the exact limit 0.
     */
    static double logistic(double x) {
        return 1 / onePlusExp(-Math.min(LOGISTIC_CLAMP, x));
    }

    /** {@code 1 - 2 / (1 + e^2x)}, with inputs below -20 clamped to -20 for the same reason. */
    static double tanh(double x) {
        return 1 - 2 / onePlusExp(2 * Math.max(-TANH_CLAMP, x));
    }

    /*
     * e^x = (e^(x/32))^32: the inner exponential by a degree-15 polynomial, then five squarings. The chain of
     * dependent operations is what a single query of a chained network waits for, once per node, so it is kept
     * short: the polynomial is evaluated by Estrin's scheme (depth 4 instead of Horner's 15) directly in x, with
     * each coefficient prescaled by the exact power of two that the reduction x/32 would have contributed, and
     * only five squarings (ten before, after a degree-7 polynomial: 18 dependent operations, now 9). Fewer
     * squarings also amplify the polynomial's rounding less: 1.5e-14 relative error instead of 3e-13.
     *
     * C_i approximate e^t = sum C_i t^i on |t| <= 1.25 (40/32) in relative error (5e-17; a least-squares fit
     * iterated towards minimax), with C_0 = 1 so that e^0 is exactly 1. All are positive, so for positive
     * arguments every intermediate is positive and growing: large arguments overflow to infinity, never to NaN.
     */
    private static final double C1 = 1.0000000000000004, C2 = 0.5000000000000017, C3 = 0.1666666666666531,
            C4 = 0.041666666666634745, C5 = 0.008333333333432884, C6 = 0.0013888888890861723,
            C7 = 0.0001984126980997449, C8 = 2.480158673764228e-05, C9 = 2.7557324158006872e-06,
            C10 = 2.755740390152405e-07, C11 = 2.5051704217366333e-08, C12 = 2.0869864580731245e-09,
            C13 = 1.6074815455584327e-10, C14 = 1.1758125767920104e-11, C15 = 7.471185268731352e-13;
    /** The coefficients of the polynomial in {@code x}, for {@code e^x}: {@code C_i 2^(-5i)} (x/32), exact. */
    private static final double E1 = scaled(C1, -5), E2 = scaled(C2, -10), E3 = scaled(C3, -15),
            E4 = scaled(C4, -20), E5 = scaled(C5, -25), E6 = scaled(C6, -30), E7 = scaled(C7, -35),
            E8 = scaled(C8, -40), E9 = scaled(C9, -45), E10 = scaled(C10, -50), E11 = scaled(C11, -55),
            E12 = scaled(C12, -60), E13 = scaled(C13, -65), E14 = scaled(C14, -70), E15 = scaled(C15, -75);
    /** The same for {@code e^2x} (tanh's): {@code C_i 2^(-4i)} (2x/32), exact. */
    private static final double T1 = scaled(C1, -4), T2 = scaled(C2, -8), T3 = scaled(C3, -12),
            T4 = scaled(C4, -16), T5 = scaled(C5, -20), T6 = scaled(C6, -24), T7 = scaled(C7, -28),
            T8 = scaled(C8, -32), T9 = scaled(C9, -36), T10 = scaled(C10, -40), T11 = scaled(C11, -44),
            T12 = scaled(C12, -48), T13 = scaled(C13, -52), T14 = scaled(C14, -56), T15 = scaled(C15, -60);

    private static double scaled(double c, int powerOfTwo) {
        return Math.scalb(c, powerOfTwo);
    }

    /**
     * {@code e^x}, relative error below 1.5e-14 for {@code |x| <= 40}. Above 40 the error grows (the polynomial
     * is fitted on the reduced range only: 5e-9 at 100, and the result stays below {@code e^x}) until the result
     * overflows to infinity near 1100; below -40 the polynomial eventually changes sign, which is why callers clamp
     * that side.
     */
    static double exp(double x) {
        double r = pow16(estrin(x, E1, E2, E3, E4, E5, E6, E7, E8, E9, E10, E11, E12, E13, E14, E15));
        return r * r;
    }

    /**
     * {@code 1 + exp(x)} with the last squaring and the addition fused ({@code fma(r, r, 1)}): one operation less
     * on the chain, and one rounding less.
     */
    static double onePlusExp(double x) {
        double r = pow16(estrin(x, E1, E2, E3, E4, E5, E6, E7, E8, E9, E10, E11, E12, E13, E14, E15));
        return Math.fma(r, r, 1);
    }

    /** {@link #logistic} at the clamp, the value of every input from 40 on. */
    private static final double LOGISTIC_AT_CLAMP = logistic(LOGISTIC_CLAMP);
    /** {@link #tanh} at the clamp, the value of every input from -20 down. */
    private static final double TANH_AT_CLAMP = tanh(-TANH_CLAMP);

    /**
     * {@link #logistic}, bit for bit, with a shorter chain of dependent operations for single queries, where a
     * network's latency is the sum of its activations' latencies. The clamp becomes a choice between the result
     * and the constant at the clamp, and the negation of {@code x} goes into the odd coefficients: the polynomial
     * meets {@code -x} only in products {@code c (-x)}, which equal {@code (-c) x} exactly, and in {@code x^2}.
     * (A NaN takes the plain path, which gives it the sign bit of its negation; the test is off the chain.)
     */
    static double logisticShortChain(double x) {
        if (x != x) {
            return logistic(x);
        }
        double r = pow16(estrin(x, -E1, E2, -E3, E4, -E5, E6, -E7, E8, -E9, E10, -E11, E12, -E13, E14, -E15));
        double y = 1 / Math.fma(r, r, 1);
        return x >= LOGISTIC_CLAMP ? LOGISTIC_AT_CLAMP : y;
    }

    /**
     * {@link #tanh}, bit for bit, shortened as {@link #logisticShortChain} is: the doubling of {@code x} goes into
     * the coefficients (every intermediate of the polynomial is then an exact power of two times the one from
     * {@code 2x}; where one of the two overflows, both results are infinite).
     */
    static double tanhShortChain(double x) {
        double r = pow16(estrin(x, T1, T2, T3, T4, T5, T6, T7, T8, T9, T10, T11, T12, T13, T14, T15));
        double y = 1 - 2 / Math.fma(r, r, 1);
        return x <= -TANH_CLAMP ? TANH_AT_CLAMP : y;
    }

    /**
     * {@code 1 + c1 x + ... + c15 x^15} by Estrin's scheme: pairs {@code c_2k + c_2k+1 x}, then pairs of pairs
     * with {@code x^2}, with {@code x^4}, and with {@code x^8}, every step a fused multiply-add.
     */
    private static double estrin(double x, double c1, double c2, double c3, double c4, double c5, double c6,
                                 double c7, double c8, double c9, double c10, double c11, double c12, double c13,
                                 double c14, double c15) {
        double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
        double p0 = Math.fma(Math.fma(c3, x, c2), x2, Math.fma(c1, x, 1));
        double p1 = Math.fma(Math.fma(c7, x, c6), x2, Math.fma(c5, x, c4));
        double p2 = Math.fma(Math.fma(c11, x, c10), x2, Math.fma(c9, x, c8));
        double p3 = Math.fma(Math.fma(c15, x, c14), x2, Math.fma(c13, x, c12));
        return Math.fma(Math.fma(p3, x4, p2), x8, Math.fma(p1, x4, p0));
    }

    /** {@code r^16}, rounded after every squaring (the first four of {@link #exp}'s five). */
    private static double pow16(double r) {
        r *= r;
        r *= r;
        r *= r;
        return r * r;
    }
}
