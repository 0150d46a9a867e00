package org.evojoint.training;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.HashSet;
import java.util.Set;
import java.util.stream.Stream;

import org.evojoint.network.BatchKernel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every RPROP variant reproduces the trajectory of an independent implementation of the papers
 * ({@code reference/rprop_reference.py}), and each trainer keeps its own variant.
 */
class RpropReferenceTest {

    private static final RpropReference REF = RpropReference.load();
    private static final double REL = 1e-10;

    static Stream<Arguments> variants() {
        return Stream.of(0.1, 0.5).flatMap(step -> Stream.of(RpropVariant.values()).map(v -> Arguments.of(v, step)));
    }

    @ParameterizedTest(name = "{0}, initial step {1}")
    @MethodSource("variants")
    void trainerReproducesTheReferenceTrajectory(RpropVariant v, double step) {
        double[] expected = REF.trajectory(v, step);
        Trainer trainer = new Trainer(RpropReference.settings(v, step), 0, StopMeasure.SSE);

        TrainingResult r = trainer.train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, step);

        assertThat(r.epochs()).isEqualTo(RpropReference.EPOCHS);
        assertThat(r.stopped()).isFalse();
        assertClose(r.trajectory(), expected);
        assertThat(r.sse()).isEqualTo(r.trajectory()[RpropReference.EPOCHS]);
        assertThat(r.mse()).isEqualTo(r.sse() / (REF.patterns.size() * 4.0));
        assertThat(new BatchKernel(REF.topology).sse(r.params(), REF.patterns)).isEqualTo(r.sse());
    }

    @Test
    void theReferenceTellsTheVariantsApart() {
        // otherwise the test above could not catch a variant mix-up; at step 0.1 iRprop+ never backtracks
        // (the error never rises), so it equals iRprop-, which 0.5 separates
        Set<Double> finals = new HashSet<>();
        for (RpropVariant v : RpropVariant.values()) {
            double[] t = REF.trajectory(v, 0.5);
            assertThat(t).hasSize(RpropReference.EPOCHS + 1);
            finals.add(t[RpropReference.EPOCHS]);
        }
        assertThat(finals).hasSize(4);
        assertThat(REF.trajectory(RpropVariant.RPROP_PLUS, 0.1)[RpropReference.EPOCHS])
                .isNotEqualTo(REF.trajectory(RpropVariant.RPROP_MINUS, 0.1)[RpropReference.EPOCHS]);
    }

    @Test
    void interleavedRpropInstancesEachFollowTheirOwnVariant() {
        // two update rules stepping alternately on one kernel: a shared (static) variant, Encog's trap, fails
        RpropVariant[] vs = {RpropVariant.IRPROP_PLUS, RpropVariant.RPROP_MINUS, RpropVariant.RPROP_PLUS,
                RpropVariant.IRPROP_MINUS};
        Rprop[] rules = new Rprop[vs.length];
        double[][] w = new double[vs.length][], traj = new double[vs.length][RpropReference.EPOCHS + 1];
        for (int i = 0; i < vs.length; i++) {
            rules[i] = new Rprop(RpropReference.settings(vs[i], 0.5), REF.initial.length);
            w[i] = REF.initial.clone();
        }
        BatchKernel k = new BatchKernel(REF.topology);
        double[] g = new double[REF.initial.length];

        for (int epoch = 0; epoch <= RpropReference.EPOCHS; epoch++) {
            for (int i = 0; i < vs.length; i++) {
                double sse = k.gradient(w[i], REF.patterns, g);
                traj[i][epoch] = sse;
                if (epoch < RpropReference.EPOCHS) {
                    rules[i].update(w[i], g, sse);
                }
            }
        }

        for (int i = 0; i < vs.length; i++) {
            assertThat(rules[i].settings().variant()).isEqualTo(vs[i]);
            assertClose(traj[i], REF.trajectory(vs[i], 0.5));
        }
    }

    @Test
    void trainersWithDifferentVariantsDoNotInfluenceEachOther() {
        Trainer plus = new Trainer(RpropReference.settings(RpropVariant.IRPROP_PLUS, 0.5), 0, StopMeasure.SSE);
        Trainer minus = new Trainer(RpropReference.settings(RpropVariant.IRPROP_MINUS, 0.5), 0, StopMeasure.SSE);

        TrainingResult a1 = plus.train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, 0.5);
        TrainingResult b = minus.train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, 0.5);
        TrainingResult a2 = plus.train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, 0.5);

        assertClose(a1.trajectory(), REF.trajectory(RpropVariant.IRPROP_PLUS, 0.5));
        assertClose(b.trajectory(), REF.trajectory(RpropVariant.IRPROP_MINUS, 0.5));
        assertThat(a2.trajectory()).isEqualTo(a1.trajectory());
        assertThat(a2.params()).isEqualTo(a1.params());
        assertThat(plus.rprop().variant()).isEqualTo(RpropVariant.IRPROP_PLUS);
    }

    @Test
    void trainingTheInitialStepOverridesTheSettingsStep() {
        // the genome's evolved initial step wins over the settings' one
        Trainer t = new Trainer(RpropReference.settings(RpropVariant.RPROP_MINUS, 0.1), 0, StopMeasure.SSE);

        TrainingResult r = t.train(REF.topology, REF.initial, REF.patterns, RpropReference.EPOCHS, 0.5);

        assertClose(r.trajectory(), REF.trajectory(RpropVariant.RPROP_MINUS, 0.5));
    }

    @Test
    void stepsStayWithinTheirBounds() {
        RpropSettings s = new RpropSettings(RpropVariant.RPROP_MINUS, 1.2, 0.5, 0.1, 0.01, 0.3);
        Rprop rule = new Rprop(s, REF.initial.length);
        BatchKernel k = new BatchKernel(REF.topology);
        double[] w = REF.initial.clone(), g = new double[w.length];
        boolean sawMax = false, sawMin = false;

        for (int epoch = 0; epoch < 200; epoch++) {
            double sse = k.gradient(w, REF.patterns, g);
            rule.update(w, g, sse);
            for (double step : rule.steps()) {
                assertThat(step).isBetween(0.01, 0.3);
                sawMax |= step == 0.3;
                sawMin |= step == 0.01;
            }
        }
        assertThat(sawMax).as("a step reached maxStep").isTrue();
        assertThat(sawMin).as("a step reached minStep").isTrue();
    }

    private static void assertClose(double[] actual, double[] expected) {
        assertThat(actual).hasSameSizeAs(expected);
        for (int i = 0; i < expected.length; i++) {
            assertThat(actual[i]).as("SSE after %d updates", i)
                    .isCloseTo(expected[i], within(REL * Math.abs(expected[i])));
        }
    }
}
