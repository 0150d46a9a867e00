package org.evojoint.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.training.WorkloadW1;

/**
 * The measurements behind {@code evojoint bench}. Each reports the median of several timed repetitions after
 * warm-up runs, so that the JIT has compiled the kernels.
 */
final class Benchmarks {

    private Benchmarks() {
    }

    /** Seconds of one W1 training run (single thread). */
    static double w1Seconds(WorkloadW1 w1) {
        long t0 = System.nanoTime();
        w1.train();
        return (System.nanoTime() - t0) / 1e9;
    }

    /** Median training throughput on W1 in connection updates per second, and the median seconds per run. */
    static double[] w1Cups(int repetitions) {
        WorkloadW1 w1 = WorkloadW1.create();
        for (int i = 0; i < 12; i++) {
            w1Seconds(w1); // warm-up: HotSpot recompiles the kernel for several runs before it settles
        }
        double[] s = new double[repetitions];
        for (int i = 0; i < repetitions; i++) {
            s[i] = w1Seconds(w1);
        }
        double median = median(s);
        return new double[] {w1.connectionUpdates() / median, median};
    }

    /** A star-shaped polygon about Y with {@code n} vertices whose radii vary between 40 and 100 degrees. */
    static PolygonConstraint polygon(int n) {
        List<Vec3> v = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double phi = 2 * Math.PI * i / n;
            double r = Math.toRadians(70 + 30 * Math.cos(phi) + (i % 3 == 1 ? -6 : 0));
            v.add(new Vec3(Math.sin(r) * Math.cos(phi), Math.cos(r), Math.sin(r) * Math.sin(phi)));
        }
        return PolygonConstraint.of(Vec3.Y, v);
    }

    /** Passes over the query set per timing: a set small enough to stay in cache, queried about 100,000 times. */
    static final int PASSES = 100;

    /** Swings of {@code limbAxis} (the orientations the samples' nets were trained on), one per row. */
    static double[][] queries(int n, Vec3 limbAxis) {
        Rng rng = Rng.seeded(99);
        double[][] q = new double[n][4];
        for (double[] x : q) {
            new SamplerSpec.Swing().sample(rng, limbAxis, x);
        }
        return q;
    }

    /** Median nanoseconds per exact correction (correction and corrected orientation) of {@code joint}. */
    static double exactQueryNanos(Joint joint, double[][] qs, int repetitions) {
        Joint.Corrector c = joint.newCorrector();
        double[] k = new double[4], out = new double[4];
        return nanosPerQuery(qs, repetitions, q -> {
            c.correction(q, 0, k, 0);
            QuaternionArrays.multiply(k, 0, q, 0, out, 0);
            return out[0];
        });
    }

    /**
     * Median nanoseconds per network correction: evaluate, normalise the output, and apply it (target
     * {@code correction}: {@code o q}).
     */
    static double networkQueryNanos(Network net, double[][] qs, int repetitions) {
        QueryEvaluator e = net.newQuery();
        double[] o = new double[4], out = new double[4];
        return nanosPerQuery(qs, repetitions, q -> {
            e.evaluate(q, 0, o, 0);
            QuaternionArrays.normalizeInPlace(o, 0);
            QuaternionArrays.multiply(o, 0, q, 0, out, 0);
            return out[0];
        });
    }

    /** A query whose result is consumed, so that the JIT cannot drop the work. */
    @FunctionalInterface
    interface Query {
        double run(double[] q);
    }

    private static double nanosPerQuery(double[][] qs, int repetitions, Query query) {
        double[] s = new double[repetitions];
        double sink = 0;
        for (int r = -3; r < repetitions; r++) { // three untimed rounds let the JIT compile the query
            long t0 = System.nanoTime();
            for (int pass = 0; pass < PASSES; pass++) {
                for (double[] q : qs) {
                    sink += query.run(q);
                }
            }
            if (r >= 0) {
                s[r] = (System.nanoTime() - t0) / ((double) qs.length * PASSES);
            }
        }
        return sink == 42 ? -1 : median(s);
    }

    /** Orientations in a batch: a crowd of characters' joints, or an animation track, corrected at once. */
    static final int BATCH = 4096;
    /** Passes over the batch per timing (about 0.1 s), and untimed rounds before the timed ones. */
    static final int BATCH_PASSES = 25, BATCH_WARMUP = 8;

    /**
     * {@code n} orientations component-major ({@code [component][i]}): uniform random rotations, twist about the
     * limb included, or swings of {@code limbAxis} only.
     */
    static double[][] orientations(int n, boolean twist, Vec3 limbAxis) {
        Rng rng = Rng.seeded(twist ? 101 : 102);
        SamplerSpec sampler = twist ? new SamplerSpec.Uniform() : new SamplerSpec.Swing();
        double[][] q = new double[4][n];
        double[] x = new double[4];
        for (int i = 0; i < n; i++) {
            sampler.sample(rng, limbAxis, x);
            for (int c = 0; c < 4; c++) {
                q[c][i] = x[c];
            }
        }
        return q;
    }

    /**
     * Median network corrections per second of a batch through the library's batch API, the path {@code correct
     * --in} takes: {@link NetworkCorrector#correct(double[][], int, double[][])} evaluates all of {@code qs} tile by
     * tile with the batch kernel (after taking each swing, for a net in swing mode), then normalises and applies
     * each output.
     */
    static double networkBatchPerSecond(NetFile net, double[][] qs, int repetitions) {
        NetworkCorrector corrector = new NetworkCorrector(net);
        int n = qs[0].length;
        double[][] corrected = new double[4][n];
        return perSecond(n, repetitions, () -> {
            corrector.correct(qs, n, corrected);
            return corrected[0][n - 1];
        });
    }

    /** Median exact corrections per second of the same batch, one orientation after another. */
    static double exactBatchPerSecond(Joint joint, double[][] qs, int repetitions) {
        Joint.Corrector c = joint.newCorrector();
        int n = qs[0].length;
        double[] q = new double[4], k = new double[4], out = new double[4];
        double[][] corrected = new double[4][n];
        return perSecond(n, repetitions, () -> {
            double sink = 0;
            for (int i = 0; i < n; i++) {
                for (int cmp = 0; cmp < 4; cmp++) {
                    q[cmp] = qs[cmp][i];
                }
                c.correction(q, 0, k, 0);
                QuaternionArrays.multiply(k, 0, q, 0, out, 0);
                for (int cmp = 0; cmp < 4; cmp++) {
                    corrected[cmp][i] = out[cmp];
                }
                sink += out[0];
            }
            return sink;
        });
    }

    private static double perSecond(int n, int repetitions, java.util.function.DoubleSupplier batch) {
        double[] s = new double[repetitions];
        double sink = 0;
        for (int r = -BATCH_WARMUP; r < repetitions; r++) { // untimed rounds: the JIT compiles the kernel
            long t0 = System.nanoTime();
            for (int pass = 0; pass < BATCH_PASSES; pass++) {
                sink += batch.getAsDouble();
            }
            if (r >= 0) {
                s[r] = (double) n * BATCH_PASSES / ((System.nanoTime() - t0) / 1e9);
            }
        }
        return sink == 42 ? -1 : median(s);
    }

    static double median(double[] a) {
        double[] c = a.clone();
        Arrays.sort(c);
        return c.length % 2 == 1 ? c[c.length / 2] : (c[c.length / 2 - 1] + c[c.length / 2]) / 2;
    }

    /** "model name" of the first CPU, cores, and the JVM: the machine a figure was measured on. */
    static String machine() {
        String cpu = "unknown CPU";
        try {
            for (String line : Files.readAllLines(Path.of("/proc/cpuinfo"))) {
                if (line.startsWith("model name")) {
                    cpu = line.substring(line.indexOf(':') + 1).trim();
                    break;
                }
            }
        } catch (Exception e) {
            // not Linux: the JVM's view is all there is
        }
        return cpu + ", " + Runtime.getRuntime().availableProcessors() + " cores, Java "
                + System.getProperty("java.version") + " (" + System.getProperty("java.vm.name") + ")"
                + objectAlignment();
    }

    /**
     * The JVM's object alignment when it is not the usual 8 bytes. The training figure depends on it: the
     * launcher asks for 64 (docs/performance.md), a plain {@code java -jar} gets 8.
     */
    static String objectAlignment() {
        try {
            String v = java.lang.management.ManagementFactory
                    .getPlatformMXBean(com.sun.management.HotSpotDiagnosticMXBean.class)
                    .getVMOption("ObjectAlignmentInBytes").getValue();
            return ", objects aligned to " + v + " bytes";
        } catch (RuntimeException | LinkageError e) {
            return ""; // not HotSpot
        }
    }
}
