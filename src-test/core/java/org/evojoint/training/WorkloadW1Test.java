package org.evojoint.training;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Workload W1 is one fixed definition: the same network, data and initial weights in every JVM. */
class WorkloadW1Test {

    @Test
    void isTheDocumentedWorkload() {
        WorkloadW1 w1 = WorkloadW1.create();

        assertThat(w1.topology().parameterCount()).isEqualTo(184);
        assertThat(w1.topology().hiddenCount()).isEqualTo(20);
        assertThat(w1.data().size()).isEqualTo(2000);
        assertThat(w1.connectionUpdates()).isEqualTo(184L * 2000 * 500);
        assertThat(w1.trainer().rprop().variant()).isEqualTo(RpropVariant.IRPROP_MINUS);
        double largest = java.util.Arrays.stream(w1.initialWeights()).map(Math::abs).max().orElseThrow();
        assertThat(largest).isPositive().isLessThanOrEqualTo(0.1);
    }

    @Test
    void isTheSameEveryTimeAndHandsOutCopies() {
        WorkloadW1 a = WorkloadW1.create(), b = WorkloadW1.create();

        assertThat(a.data()).isEqualTo(b.data());
        assertThat(a.initialWeights()).containsExactly(b.initialWeights());
        double[] w = a.initialWeights();
        w[0] = 42;
        assertThat(a.initialWeights()[0]).isNotEqualTo(42);
    }

    @Test
    void aRunTakesEveryEpochAndLearns() {
        WorkloadW1 w1 = WorkloadW1.create();

        TrainingResult r = w1.train();

        assertThat(r.epochs()).isEqualTo(WorkloadW1.EPOCHS);
        assertThat(r.stopped()).isFalse();
        assertThat(r.sse()).isLessThan(r.trajectory()[0] / 10);
    }
}
