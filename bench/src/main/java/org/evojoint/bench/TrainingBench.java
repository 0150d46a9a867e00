package org.evojoint.bench;

import java.util.concurrent.TimeUnit;

import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.network.Activation;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One full-batch gradient epoch of workload W1 (performance.md): 4-20-4 logistic/linear, fully connected with
 * biases (184 parameters), 2000 patterns. CUPS = 184 * 2000 / (seconds per epoch).
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@State(Scope.Thread)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = "-XX:ObjectAlignmentInBytes=64") // as the launcher runs it (docs/performance.md)
public class TrainingBench {

    PatternSet data;
    Topology topology;
    BatchKernel kernel;
    double[] params, grad;

    @Setup
    public void setup() {
        Rng rng = Rng.seeded(42);
        PatternSet.Builder b = new PatternSet.Builder(2000);
        double[] q = new double[4], t = new double[4];
        for (int i = 0; i < 2000; i++) {
            new SamplerSpec.Uniform().sample(rng, Vec3.Y, q);
            for (int c = 0; c < 4; c++) {
                t[c] = Math.sin(3 * q[c] + c);
            }
            b.add(q, t, true);
        }
        data = b.build();
        topology = Topology.layered(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        kernel = new BatchKernel(topology);
        params = new double[topology.parameterCount()];
        for (int i = 0; i < params.length; i++) {
            params[i] = rng.nextDouble(-0.5, 0.5);
        }
        grad = new double[params.length];
    }

    @Benchmark
    public double gradientEpoch() {
        return kernel.gradient(params, data, grad);
    }

    @Benchmark
    public double forwardEpoch() {
        return kernel.sse(params, data);
    }
}
