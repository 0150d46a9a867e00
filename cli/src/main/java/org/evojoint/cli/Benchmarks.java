package org.evojoint.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.Trainer;
import org.evojoint.training.WeightInit;

/**
 * The measurements behind {@code evojoint bench}. Each reports the median of several timed repetitions after
 * warm-up runs, so that the JIT has compiled the kernels.
 */
final class Benchmarks {

    private Benchmarks() {
    }

    /** Workload W1 of docs/performance.md: 4-20-4 fully connected, 184 parameters, 2000 patterns, 500 epochs. */
    static final int W1_PATTERNS = 2000, W1_EPOCHS = 500;

    static PatternSet w1Data() {
        Rng rng = Rng.seeded(2024);
        Joint joint = new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(Vec3.Y, 20));
        Joint.Corrector c = joint.newCorrector();
        PatternSet.Builder b = new PatternSet.Builder(W1_PATTERNS);
        double[] q = new double[4], k = new double[4];
        for (int i = 0; i < W1_PATTERNS; i++) {
            new SamplerSpec.Uniform().sample(rng, Vec3.Y, q);
            boolean valid = c.correction(q, 0, k, 0);
            b.add(q, k, valid);
        }
        return b.build();
    }

    /** Seconds of one W1 training run (single thread). */
    static double w1Seconds(PatternSet data, Topology t, double[] init) {
        Trainer trainer = new Trainer(RpropSettings.DEFAULT.withVariant(RpropVariant.IRPROP_MINUS), 0, StopMeasure.SSE);
        long t0 = System.nanoTime();
        trainer.train(t, init, data, W1_EPOCHS, 0.1);
        return (System.nanoTime() - t0) / 1e9;
    }

    /** Median training throughput on W1 in connection updates per second. */
    static double[] w1Cups(int repetitions) {
        PatternSet data = w1Data();
        Topology t = Topology.layered(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        double[] init = WeightInit.initialize(t, WeightInit.UNIFORM, 0.1, Rng.seeded(7));
        for (int i = 0; i < 12; i++) {
            w1Seconds(data, t, init); // warm-up: HotSpot recompiles the kernel for several runs before it settles
        }
        double[] s = new double[repetitions];
        for (int i = 0; i < repetitions; i++) {
            s[i] = w1Seconds(data, t, init);
        }
        double median = median(s);
        double cups = (double) t.parameterCount() * W1_PATTERNS * W1_EPOCHS / median;
        return new double[] {cups, median};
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

    static double[][] queries(int n) {
        Rng rng = Rng.seeded(99);
        double[][] q = new double[n][4];
        for (double[] x : q) {
            new SamplerSpec.Swing().sample(rng, Vec3.Y, x);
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
