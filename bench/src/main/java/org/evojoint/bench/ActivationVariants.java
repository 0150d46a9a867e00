package org.evojoint.bench;

import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.*;

@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@State(Scope.Thread)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 3, time = 1)
@Fork(1)
public class ActivationVariants {
    @Param({"128", "512"})
    int m;
    double[] y, z, v, w;

    @Setup
    public void setup() {
        y = new double[m];
        z = new double[m];
        v = new double[m];
        w = new double[m];
        for (int p = 0; p < m; p++) {
            y[p] = (p - m / 2) * 0.05;
            v[p] = -y[p];
        }
    }

    static double expH(double x) {
        double t = x * 0x1p-10;
        double r = 1 + t * (1 + t * (1.0 / 2 + t * (1.0 / 6 + t * (1.0 / 24 + t * (1.0 / 120
                + t * (1.0 / 720 + t * (1.0 / 5040)))))));
        r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r;
        return r;
    }

    static double expE(double x) {
        double t = x * 0x1p-10;
        double t2 = t * t, t4 = t2 * t2;
        double c01 = 1 + t, c23 = 0.5 + t * (1.0 / 6), c45 = 1.0 / 24 + t * (1.0 / 120), c67 = 1.0 / 720 + t * (1.0 / 5040);
        double r = (c01 + t2 * c23) + t4 * (c45 + t2 * c67);
        r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r;
        return r;
    }

    static double exp7(double x) {
        double t = x * 0x1p-7;
        double t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
        double a0 = 1 + t, a1 = 1.0 / 2 + t * (1.0 / 6), a2 = 1.0 / 24 + t * (1.0 / 120), a3 = 1.0 / 720 + t * (1.0 / 5040);
        double a4 = 1.0 / 40320 + t * (1.0 / 362880), a5 = 1.0 / 3628800 + t * (1.0 / 39916800);
        double r = ((a0 + t2 * a1) + t4 * (a2 + t2 * a3)) + t8 * (a4 + t2 * a5);
        r *= r; r *= r; r *= r; r *= r; r *= r; r *= r; r *= r;
        return r;
    }

    @Benchmark
    public double[] exp7Min() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + exp7(-Math.min(40, y[p])));
        }
        return z;
    }

    @Benchmark
    public double[] hornerClamp() {
        for (int p = 0; p < m; p++) {
            double x = Math.max(-40, Math.min(40, y[p]));
            z[p] = 1 / (1 + expH(-x));
        }
        return z;
    }

    @Benchmark
    public double[] horner() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + expH(-y[p]));
        }
        return z;
    }

    @Benchmark
    public double[] estrin() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + expE(-y[p]));
        }
        return z;
    }

    @Benchmark
    public double[] estrinClamp() {
        for (int p = 0; p < m; p++) {
            double x = Math.max(-40, Math.min(40, y[p]));
            z[p] = 1 / (1 + expE(-x));
        }
        return z;
    }

    @Benchmark
    public double[] hornerMin() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + expH(-Math.min(40, y[p])));
        }
        return z;
    }

    @Benchmark
    public double[] hornerTwoArrays() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + expH(-Math.min(40, y[p])));
            w[p] = 1 / (1 + expH(-Math.min(40, v[p])));
        }
        return z;
    }

    @Benchmark
    public double[] mathExp() {
        for (int p = 0; p < m; p++) {
            z[p] = 1 / (1 + Math.exp(-y[p]));
        }
        return z;
    }

    @Benchmark
    public double[] axpy() {
        for (int p = 0; p < m; p++) {
            z[p] += 0.3 * y[p];
        }
        return z;
    }
}
