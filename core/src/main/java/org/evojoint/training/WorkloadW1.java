package org.evojoint.training;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * Workload W1, the reference training benchmark of docs/performance.md, defined once for {@code evojoint bench}
 * and the JMH benchmarks: a 4-20-4 network (logistic hidden units, identity outputs, fully connected with biases:
 * 184 parameters) trained by full-batch iRprop- for 500 epochs on 2000 patterns (uniform random unit quaternions
 * and their exact corrections for a 20-degree cone about Y), float64. Its throughput is counted in connection
 * updates per second: {@link #connectionUpdates()} per run.
 *
 * <p>Immutable: the data and initial weights are made from fixed seeds, the same in every JVM.
 */
public final class WorkloadW1 {

    public static final int PATTERNS = 2000, EPOCHS = 500, HIDDEN = 20;
    /** RPROP's initial step. */
    public static final double INITIAL_STEP = 0.1;

    private final Topology topology;
    private final PatternSet data;
    private final double[] initialWeights;
    private final Trainer trainer;

    private WorkloadW1() {
        topology = Topology.layered(4, HIDDEN, 4, Activation.LOGISTIC, Activation.IDENTITY);
        data = patterns();
        initialWeights = WeightInit.initialize(topology, WeightInit.UNIFORM, 0.1, Rng.seeded(7));
        trainer = new Trainer(RpropSettings.DEFAULT.withVariant(RpropVariant.IRPROP_MINUS), 0, StopMeasure.SSE);
    }

    /** The workload (builds its 2000 patterns: a few milliseconds). */
    public static WorkloadW1 create() {
        return new WorkloadW1();
    }

    private static PatternSet patterns() {
        Rng rng = Rng.seeded(2024);
        Joint.Corrector c = new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(Vec3.Y, 20)).newCorrector();
        PatternSet.Builder b = new PatternSet.Builder(PATTERNS);
        double[] q = new double[4], k = new double[4];
        SamplerSpec sampler = new SamplerSpec.Uniform();
        for (int i = 0; i < PATTERNS; i++) {
            sampler.sample(rng, Vec3.Y, q);
            boolean valid = c.correction(q, 0, k, 0);
            b.add(q, k, valid);
        }
        return b.build();
    }

    public Topology topology() {
        return topology;
    }

    public PatternSet data() {
        return data;
    }

    /** A copy of the initial weights (uniform in [-0.1, 0.1], seed 7). */
    public double[] initialWeights() {
        return initialWeights.clone();
    }

    /** iRprop- with the default settings, no early stop: every run takes all {@link #EPOCHS} epochs. */
    public Trainer trainer() {
        return trainer;
    }

    /** One training run from the initial weights: the timed unit of the benchmark. */
    public TrainingResult train() {
        return trainer.train(topology, initialWeights, data, EPOCHS, INITIAL_STEP);
    }

    /** Connection updates in one run: parameters x patterns x epochs (the SNNS {@code netperf} definition). */
    public long connectionUpdates() {
        return (long) topology.parameterCount() * PATTERNS * EPOCHS;
    }
}
