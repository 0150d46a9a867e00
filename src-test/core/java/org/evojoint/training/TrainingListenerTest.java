package org.evojoint.training;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.network.BatchKernel;
import org.junit.jupiter.api.Test;

/** A training listener sees every epoch's SSE, exactly the trajectory, and can cancel; results are copies. */
class TrainingListenerTest {

    private static final RpropReference REF = RpropReference.load();

    private static Trainer trainer() {
        return new Trainer(RpropReference.settings(RpropVariant.IRPROP_PLUS, 0.1), 0, StopMeasure.SSE);
    }

    @Test
    void theListenerSeesEveryEpochsSseAsTheTrajectoryHasIt() {
        List<Integer> epochs = new ArrayList<>();
        List<Double> sses = new ArrayList<>();

        TrainingResult r = trainer().train(REF.topology, REF.initial, REF.patterns, 40, 0.1, (e, sse) -> {
            epochs.add(e);
            sses.add(sse);
            return true;
        });

        assertThat(r.cancelled()).isFalse();
        assertThat(epochs).hasSize(41).isEqualTo(java.util.stream.IntStream.rangeClosed(0, 40).boxed().toList());
        double[] traj = r.trajectory();
        assertThat(sses).hasSize(traj.length);
        for (int e = 0; e < traj.length; e++) {
            assertThat(Double.doubleToRawLongBits(sses.get(e))).as("epoch %d", e)
                    .isEqualTo(Double.doubleToRawLongBits(traj[e]));
        }
        // listening changes nothing
        TrainingResult plain = trainer().train(REF.topology, REF.initial, REF.patterns, 40, 0.1);
        assertThat(plain.params()).isEqualTo(r.params());
        assertThat(plain.trajectory()).isEqualTo(traj);
    }

    @Test
    void aCancelledTrainingEndsAtThatEpochWithItsParameters() {
        TrainingResult r = trainer().train(REF.topology, REF.initial, REF.patterns, 40, 0.1, (e, sse) -> e < 7);
        TrainingResult seven = trainer().train(REF.topology, REF.initial, REF.patterns, 7, 0.1);

        assertThat(r.cancelled()).isTrue();
        assertThat(r.stopped()).isFalse();
        assertThat(r.epochs()).isEqualTo(7);
        assertThat(r.params()).isEqualTo(seven.params());
        assertThat(r.trajectory()).isEqualTo(seven.trajectory());
        assertThat(r.sse()).isEqualTo(new BatchKernel(REF.topology).sse(seven.params(), REF.patterns));
    }

    @Test
    void resultsAreCopiedInAndOut() {
        TrainingResult r = trainer().train(REF.topology, REF.initial, REF.patterns, 5, 0.1);
        double p0 = r.params()[0], t0 = r.trajectory()[0];

        r.params()[0] = 1e9;
        r.trajectory()[0] = 1e9;

        assertThat(r.params()[0]).isEqualTo(p0);
        assertThat(r.trajectory()[0]).isEqualTo(t0);
    }
}
