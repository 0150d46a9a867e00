package org.evojoint.bench;

import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.*;

/** Experiments: latency of one activation as a dependent chain. */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@State(Scope.Thread)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(1)
public class QueryVariants {
    double x0 = 0.3;

    static double expH(double x) {
        double t = x * 0x1p-10;
        double r = 1 + t * (1 + t * (1.0 / 2 + t * (1.0 / 6 + t * (1.0 / 24 + t * (1.0 / 120
                + t * (1.0 / 720 + t * (1.0 / 5040)))))));
        r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r;
        return r;
    }

    /** 2^-7 reduction, degree-11 Taylor, Estrin. */
    static double exp7(double x) {
        double t = x * 0x1p-7;
        double t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
        double a0 = 1 + t, a1 = 1.0 / 2 + t * (1.0 / 6), a2 = 1.0 / 24 + t * (1.0 / 120), a3 = 1.0 / 720 + t * (1.0 / 5040);
        double a4 = 1.0 / 40320 + t * (1.0 / 362880), a5 = 1.0 / 3628800 + t * (1.0 / 39916800);
        double b0 = a0 + t2 * a1, b1 = a2 + t2 * a3, b2 = a4 + t2 * a5;
        double r = (b0 + t4 * b1) + t8 * b2;
        r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r;
        return r;
    }

    @Benchmark
    public double chainHorner() {
        double x = x0;
        for (int i = 0; i < 20; i++) {
            x = 1 / (1 + expH(-Math.max(-40, Math.min(40, x * 3 - 1))));
        }
        return x;
    }

    @Benchmark
    public double chainExp7() {
        double x = x0;
        for (int i = 0; i < 20; i++) {
            x = 1 / (1 + exp7(-Math.max(-40, Math.min(40, x * 3 - 1))));
        }
        return x;
    }

    @Benchmark
    public double chainMathExp() {
        double x = x0;
        for (int i = 0; i < 20; i++) {
            x = 1 / (1 + Math.exp(-(x * 3 - 1)));
        }
        return x;
    }
}
