package org.evojoint.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.training.WeightInit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One correction query: a network (evaluate, normalise, apply to q) against the exact polygon correction. The
 * networks are a layered 4-20-4 (every hidden node one activation away from the inputs) and the full 4-20-4 GMLP
 * of the Table I genome (hidden nodes chained: each query waits for 20 activations in a row).
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@State(Scope.Thread)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = "-XX:ObjectAlignmentInBytes=64") // as the launcher runs it (docs/performance.md)
public class QueryBench {

    @Param({"8", "16", "32", "64"})
    int vertices;

    double[][] queries;
    int next;
    QueryEvaluator layered, gmlp;
    Joint.Corrector exact;
    final double[] o = new double[4], out = new double[4], k = new double[4];

    @Setup
    public void setup() {
        Rng rng = Rng.seeded(99);
        queries = new double[1024][4];
        for (double[] q : queries) {
            new SamplerSpec.Swing().sample(rng, Vec3.Y, q);
        }
        Topology lt = Topology.layered(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        layered = Network.of(lt, WeightInit.initialize(lt, WeightInit.UNIFORM, 0.3, rng)).newQuery();
        Topology gt = Topology.complete(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        gmlp = Network.of(gt, WeightInit.initialize(gt, WeightInit.UNIFORM, 0.3, rng)).newQuery();
        List<Vec3> v = new ArrayList<>();
        for (int i = 0; i < vertices; i++) {
            double phi = 2 * Math.PI * i / vertices, r = Math.toRadians(70 + 30 * Math.cos(phi) + (i % 3 == 1 ? -6 : 0));
            v.add(new Vec3(Math.sin(r) * Math.cos(phi), Math.cos(r), Math.sin(r) * Math.sin(phi)));
        }
        exact = new Joint(Limb.along(Vec3.Y), PolygonConstraint.of(Vec3.Y, v)).newCorrector();
    }

    private double[] query() {
        next = (next + 1) & 1023;
        return queries[next];
    }

    private double network(QueryEvaluator e) {
        double[] q = query();
        e.evaluate(q, 0, o, 0);
        QuaternionArrays.normalizeInPlace(o, 0);
        QuaternionArrays.multiply(o, 0, q, 0, out, 0);
        return out[0];
    }

    @Benchmark
    public double layeredNetwork() {
        return network(layered);
    }

    @Benchmark
    public double gmlpNetwork() {
        return network(gmlp);
    }

    @Benchmark
    public double exactPolygon() {
        double[] q = query();
        exact.correction(q, 0, k, 0);
        QuaternionArrays.multiply(k, 0, q, 0, out, 0);
        return out[0];
    }
}
