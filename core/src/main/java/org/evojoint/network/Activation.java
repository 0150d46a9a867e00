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
        return 1 / (1 + exp(-Math.min(LOGISTIC_CLAMP, x)));
    }

    /** {@code 1 - 2 / (1 + e^2x)}, with inputs below -20 clamped to -20 for the same reason. */
    static double tanh(double x) {
        return 1 - 2 / (1 + exp(2 * Math.max(-TANH_CLAMP, x)));
    }

    /**
     * {@code e^x}: {@code (e^(x/1024))^1024}, the inner exponential by its degree-7 Taylor polynomial evaluated by
     * Horner's rule with fused multiply-adds (error below
     * 1e-16 for |x/1024| < 0.04), then ten squarings; relative error below 3e-13 for |x| <= 40. Above 40 the
     * error grows slowly (1e-9 at 100) until the result overflows to infinity near 727; below -40 the polynomial
     * eventually changes sign, which is why callers clamp that side.
     */
    static double exp(double x) {
        double t = x * 0x1p-10;
        return squareTenTimes(horner(Math.fma(t, 1.0 / 5040, 1.0 / 720), t));
    }

    /** {@link #logistic} at the clamp, the value of every input from 40 on. */
    private static final double LOGISTIC_AT_CLAMP = logistic(LOGISTIC_CLAMP);
    /** {@link #tanh} at the clamp, the value of every input from -20 down. */
    private static final double TANH_AT_CLAMP = tanh(-TANH_CLAMP);
    /** Inputs below this in magnitude take the plain path: their scaled value could be subnormal. */
    private static final double TINY = 0x1p-1000;

    /**
     * {@link #logistic}, bit for bit, with a shorter chain of dependent operations for single queries, where a
     * network's latency is the sum of its activations' latencies. The clamp becomes a choice between the result
     * and the constant at the clamp, and the polynomial's first step starts from {@code x} itself with the
     * coefficient prescaled by {@code -2^-10}: both products are exact (scaling by a power of two), so the fused
     * multiply-add sees the same exact product and rounds it the same way, while {@code t} is formed beside it.
     */
    static double logisticShortChain(double x) {
        if (!(Math.abs(x) >= TINY)) { // tiny, zero or NaN: the plain path (the same value)
            return logistic(x);
        }
        double t = x * -0x1p-10;
        double r = Math.fma(x, -0x1p-10 / 5040, 1.0 / 720);
        double y = 1 / (1 + squareTenTimes(horner(r, t)));
        return x >= LOGISTIC_CLAMP ? LOGISTIC_AT_CLAMP : y;
    }

    /** {@link #tanh}, bit for bit, shortened as {@link #logisticShortChain} is. */
    static double tanhShortChain(double x) {
        if (!(Math.abs(x) >= TINY)) {
            return tanh(x);
        }
        double t = x * 0x1p-9; // 2x / 1024
        double r = Math.fma(x, 0x1p-9 / 5040, 1.0 / 720);
        double y = 1 - 2 / (1 + squareTenTimes(horner(r, t)));
        return x <= -TANH_CLAMP ? TANH_AT_CLAMP : y;
    }

    /** {@link #exp}'s Taylor polynomial by Horner's rule, from its first step {@code r}. */
    private static double horner(double r, double t) {
        r = Math.fma(r, t, 1.0 / 120);
        r = Math.fma(r, t, 1.0 / 24);
        r = Math.fma(r, t, 1.0 / 6);
        r = Math.fma(r, t, 1.0 / 2);
        r = Math.fma(r, t, 1);
        return Math.fma(r, t, 1);
    }

    /** {@code r^1024}, rounded after every squaring as {@link #exp} defines it. */
    private static double squareTenTimes(double r) {
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        r *= r;
        return r * r;
    }
}
