package org.evojoint.bench;

import java.util.concurrent.TimeUnit;

import org.evojoint.dataset.PatternSet;
import org.evojoint.network.BatchKernel;
import org.evojoint.training.WorkloadW1;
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
 * Workload W1 ({@link WorkloadW1}, as {@code evojoint bench} runs it): one full-batch gradient epoch and one
 * forward epoch at its initial weights, and one whole training run. CUPS = 184 * 2000 / (seconds per epoch), or
 * {@link WorkloadW1#connectionUpdates()} / (seconds per run).
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@State(Scope.Thread)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = "-XX:ObjectAlignmentInBytes=64") // as the launcher runs it (docs/performance.md)
public class TrainingBench {

    WorkloadW1 w1;
    PatternSet data;
    BatchKernel kernel;
    double[] params, grad;

    @Setup
    public void setup() {
        w1 = WorkloadW1.create();
        data = w1.data();
        kernel = new BatchKernel(w1.topology());
        params = w1.initialWeights();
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

    @Benchmark
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    public Object trainingRun() {
        return w1.train();
    }
}
