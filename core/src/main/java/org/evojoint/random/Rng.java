package org.evojoint.random;

import java.util.Arrays;

/**
 * The one source of randomness in evojoint: xoshiro256** (Blackman and Vigna), seeded through SplitMix64.
 *
 * <p>Why our own generator rather than {@code java.util.Random} or {@code SplittableRandom}: the algorithm and
 * every derived method (doubles, bounded integers, Gaussians) are fixed here, so a seed reproduces a run on any
 * JDK, and the full state can be saved in a checkpoint and restored exactly.
 *
 * <p>Independent streams for parallel work are derived with {@link #stream(long, long...)} from a seed and a
 * path of keys (for example generation and individual index), never by sharing one generator between threads;
 * that is what makes results independent of the thread count. Instances are not thread-safe.
 */
public final class Rng {

    private long s0, s1, s2, s3;

    private Rng(long s0, long s1, long s2, long s3) {
        if ((s0 | s1 | s2 | s3) == 0) {
            s0 = 0x9E3779B97F4A7C15L; // the all-zero state is a fixed point of xoshiro
        }
        this.s0 = s0;
        this.s1 = s1;
        this.s2 = s2;
        this.s3 = s3;
    }

    /** A generator seeded from {@code seed}. */
    public static Rng seeded(long seed) {
        long[] sm = {seed};
        return new Rng(splitMix(sm), splitMix(sm), splitMix(sm), splitMix(sm));
    }

    /**
     * A generator for the stream identified by {@code seed} and a path of keys. Different paths give
     * statistically independent streams; the same path always gives the same stream.
     */
    public static Rng stream(long seed, long... path) {
        long h = mix64(seed ^ 0x5DEECE66DL);
        for (long k : path) {
            h = mix64(h + 0x9E3779B97F4A7C15L * (k + 1));
        }
        return seeded(h);
    }

    /** A generator restored from {@link #state()}. */
    public static Rng fromState(long[] state) {
        if (state.length != 4) {
            throw new IllegalArgumentException("an Rng state has 4 words, got " + state.length);
        }
        return new Rng(state[0], state[1], state[2], state[3]);
    }

    /** The full state, for checkpoints. */
    public long[] state() {
        return new long[] {s0, s1, s2, s3};
    }

    public Rng copy() {
        return new Rng(s0, s1, s2, s3);
    }

    public long nextLong() {
        long result = Long.rotateLeft(s1 * 5, 7) * 9;
        long t = s1 << 17;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = Long.rotateLeft(s3, 45);
        return result;
    }

    /** Uniform in [0, 1), 53 random bits. */
    public double nextDouble() {
        return (nextLong() >>> 11) * 0x1.0p-53;
    }

    /** Uniform in [lo, hi). */
    public double nextDouble(double lo, double hi) {
        return lo + (hi - lo) * nextDouble();
    }

    /** Uniform in [0, bound), unbiased (Lemire's multiply-and-reject). */
    public int nextInt(int bound) {
        if (bound <= 0) {
            throw new IllegalArgumentException("bound must be positive, got " + bound);
        }
        long m = (nextLong() >>> 32) * bound;
        long low = m & 0xFFFFFFFFL;
        if (low < bound) {
            long threshold = (0x100000000L - bound) % bound;
            while (low < threshold) {
                m = (nextLong() >>> 32) * bound;
                low = m & 0xFFFFFFFFL;
            }
        }
        return (int) (m >>> 32);
    }

    public boolean nextBoolean() {
        return nextLong() < 0;
    }

    /** True with probability {@code p}. */
    public boolean nextBoolean(double p) {
        return nextDouble() < p;
    }

    /** A standard normal deviate (Marsaglia's polar method; no cached second value, so no hidden state). */
    public double nextGaussian() {
        double u, v, s;
        do {
            u = 2 * nextDouble() - 1;
            v = 2 * nextDouble() - 1;
            s = u * u + v * v;
        } while (s >= 1 || s == 0);
        return u * Math.sqrt(-2 * Math.log(s) / s);
    }

    private static long splitMix(long[] state) {
        state[0] += 0x9E3779B97F4A7C15L;
        return mix64(state[0]);
    }

    private static long mix64(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    @Override
    public String toString() {
        return "Rng" + Arrays.toString(state());
    }
}
