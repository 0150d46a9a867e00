package org.evojoint.training;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.network.BatchKernel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** The stopping measures, the stopping rule (checked before updating) and the epoch limit. */
class TrainerStoppingTest {

    private static final RpropReference REF = RpropReference.load();
    private static final int N = 20, OUT = 4;

    @Test
    void measuresAreSsePerPatternAndPerPatternAndOutput() {
        assertThat(StopMeasure.SSE.of(12.5, 20, 4)).isEqualTo(12.5);
        assertThat(StopMeasure.SSE_PER_PATTERN.of(12.5, 20, 4)).isEqualTo(0.625);
        assertThat(StopMeasure.MSE.of(12.5, 20, 4)).isEqualTo(0.15625);
        // no int overflow for big sets
        assertThat(StopMeasure.MSE.of(8e9, 1_000_000_000, 4)).isEqualTo(2.0);
        for (StopMeasure m : StopMeasure.values()) {
            assertThat(StopMeasure.fromLabel(m.label())).isEqualTo(m);
        }
        assertThat(StopMeasure.fromLabel("rmse")).isNull();
    }

    @ParameterizedTest
    @EnumSource(StopMeasure.class)
    void trainingStopsAtTheFirstEpochWhoseMeasureReachesTheStopError(StopMeasure m) {
        RpropVariant v = RpropVariant.RPROP_PLUS;
        double[] full = REF.trajectory(v, 0.1);
        // a threshold between two consecutive values of the (non-monotone) reference trajectory
        int expectedStop = 25;
        double stop = m.of(full[expectedStop], N, OUT);
        for (int e = 0; e < expectedStop; e++) {
            assertThat(m.of(full[e], N, OUT)).as("no earlier epoch qualifies").isGreaterThan(stop * (1 + 1e-9));
        }
        stop *= 1 + 1e-9; // the Java trajectory agrees with the reference to ~1e-13

        TrainingResult r = new Trainer(RpropReference.settings(v, 0.1), stop, m)
                .train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, 0.1);

        assertThat(r.stopped()).isTrue();
        assertThat(r.epochs()).isEqualTo(expectedStop);
        assertThat(r.trajectory()).hasSize(expectedStop + 1);
        // stopped before updating: the parameters are those after exactly expectedStop updates
        TrainingResult limited = new Trainer(RpropReference.settings(v, 0.1), 0, m)
                .train(REF.topology, REF.initial, REF.patterns, expectedStop, 0.1);
        assertThat(limited.stopped()).isFalse();
        assertThat(r.params()).isEqualTo(limited.params());
        assertThat(r.sse()).isEqualTo(limited.sse()).isEqualTo(r.trajectory()[expectedStop]);
        assertThat(r.mse()).isEqualTo(r.sse() / (N * OUT));
    }

    @Test
    void theMeasureDecidesWhichThresholdStops() {
        // stopError 1.0: the SSE (about 18 at best) never reaches it, the SSE per pattern does, the MSE sooner
        TrainingResult sse = train(StopMeasure.SSE, 1.0);
        TrainingResult perPattern = train(StopMeasure.SSE_PER_PATTERN, 1.0);
        TrainingResult mse = train(StopMeasure.MSE, 1.0);

        assertThat(sse.stopped()).isFalse();
        assertThat(sse.epochs()).isEqualTo(RpropReference.EPOCHS);
        assertThat(perPattern.stopped()).isTrue();
        assertThat(perPattern.sse() / N).isLessThanOrEqualTo(1.0);
        assertThat(perPattern.trajectory()[perPattern.epochs() - 1] / N).isGreaterThan(1.0);
        assertThat(mse.stopped()).isTrue();
        assertThat(mse.sse() / (N * OUT)).isLessThanOrEqualTo(1.0);
        assertThat(mse.epochs()).isLessThan(perPattern.epochs());
    }

    @Test
    void alreadyGoodEnoughMeansNoUpdateAtAll() {
        TrainingResult r = train(StopMeasure.SSE, 1e6);

        assertThat(r.stopped()).isTrue();
        assertThat(r.epochs()).isZero();
        assertThat(r.trajectory()).containsExactly(new BatchKernel(REF.topology).sse(REF.initial, REF.patterns));
        assertThat(r.params()).isEqualTo(REF.initial);
    }

    @Test
    void stopErrorEqualToTheErrorStops() {
        double e0 = new BatchKernel(REF.topology).sse(REF.initial, REF.patterns);

        TrainingResult r = train(StopMeasure.SSE, e0);

        assertThat(r.stopped()).isTrue();
        assertThat(r.epochs()).isZero();
    }

    @Test
    void theEpochLimitIsRespectedAndTheTrajectoryHasOneMoreEntry() {
        for (int limit : new int[] {0, 1, 7, 33}) {
            TrainingResult r = new Trainer(RpropReference.settings(RpropVariant.IRPROP_MINUS, 0.1), 0, StopMeasure.SSE)
                    .train(REF.topology, REF.initial, REF.patterns, limit, 0.1);

            assertThat(r.epochs()).isEqualTo(limit);
            assertThat(r.stopped()).isFalse();
            assertThat(r.trajectory()).hasSize(limit + 1);
            assertThat(r.sse()).isEqualTo(r.trajectory()[limit]);
            assertThat(new BatchKernel(REF.topology).sse(r.params(), REF.patterns)).isEqualTo(r.sse());
        }
    }

    @Test
    void theInitialParametersAreNotModified() {
        double[] init = REF.initial.clone();

        train(StopMeasure.SSE, 0);

        assertThat(init).isEqualTo(REF.initial);
    }

    private static TrainingResult train(StopMeasure m, double stopError) {
        return new Trainer(RpropReference.settings(RpropVariant.IRPROP_PLUS, 0.1), stopError, m)
                .train(REF.topology, REF.initial.clone(), REF.patterns, RpropReference.EPOCHS, 0.1);
    }
}
