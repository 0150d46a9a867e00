package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Split;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.Member;
import org.evojoint.genome.Decoder;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What the listener and the results hand out cannot be changed by whoever receives it. */
class RunValuesImmutableTest {

    private static final RunConfig CONFIG = TinyRuns.config(61, "\"generations\": 2");

    @Test
    void membersAreCompleteAndImmutable(@TempDir Path tmp) throws Exception {
        List<Generation> seen = new ArrayList<>();
        List<EvolutionState> states = new ArrayList<>();
        EvolutionResult result;
        try (EvolutionRun run = EvolutionRun.create(CONFIG, tmp.resolve("run"), false)) {
            result = run.run(2, new EvolutionListener() {
                @Override
                public void generationCompleted(Generation g, EvolutionState state) {
                    seen.add(g);
                    states.add(state);
                }
            });
        }

        assertThat(seen).hasSize(2);
        Generation last = seen.get(1);
        assertThat(last.members()).hasSize(CONFIG.evolution().population());
        for (Member m : last.members()) {
            var e = states.get(1).population().get(m.index()).evaluation();
            assertThat(m.genome()).isEqualTo(states.get(1).population().get(m.index()).genome());
            assertThat(m.network().topology()).isEqualTo(Decoder.decode(
                    new org.evojoint.genome.GenomeLayout(4, 4, CONFIG.evolution(), CONFIG.training()),
                    m.genome()).topology());
            assertThat(List.of(m.fitness(), m.validationSse(), m.validationMse(), m.trainingMse(), m.initialStep()))
                    .isEqualTo(List.of(e.fitness(), e.validationSse(), e.validationMse(), e.trainingMse(),
                            e.initialStep()));
            assertThat(List.of(m.hidden(), m.links(), m.epochs(), m.epochBudget()))
                    .isEqualTo(List.of(e.hidden(), e.links(), e.epochs(), e.epochBudget()));
        }
        assertThat(last.stats().bestFitness())
                .isEqualTo(last.members().stream().mapToDouble(Member::fitness).max().orElseThrow());

        Member m = last.members().get(0);
        double[] params = m.network().parameters();
        double before = params[0];
        params[0] = 1e9;
        long[] rng = states.get(1).rngState();
        long word = rng[0];
        rng[0] ^= -1;

        assertThat(m.network().parameters()[0]).isEqualTo(before);
        assertThat(states.get(1).population().get(0).evaluation().network().parameters()[0]).isEqualTo(before);
        assertThat(states.get(1).rngState()[0]).isEqualTo(word);
        assertThatThrownBy(() -> last.members().clear()).isInstanceOf(UnsupportedOperationException.class);
        assertThatThrownBy(() -> states.get(1).population().clear()).isInstanceOf(UnsupportedOperationException.class);
        assertThatThrownBy(() -> result.metrics().remove(Split.TRAIN))
                .isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void aTrainingSummaryCopiesItsTrajectory(@TempDir Path tmp) {
        var data = org.evojoint.dataset.DatasetGenerator.generate(CONFIG.joint(), CONFIG.dataset());
        TrainingSummary s = TrainingRun.run(CONFIG, data, null, 3, tmp.resolve("train"), false);
        double first = s.trajectory()[0];

        s.trajectory()[0] = -1;

        assertThat(s.trajectory()[0]).isEqualTo(first);
        assertThat(s.trajectory()).hasSize(s.epochs() + 1);
        assertThat(s.metrics()).containsOnlyKeys(Split.TRAIN, Split.VALIDATION, Split.TEST);
        assertThatThrownBy(() -> s.metrics().clear()).isInstanceOf(UnsupportedOperationException.class);
    }

    @Test
    void aTrainingRunReportsItsEpochsAndACancelledOneWritesNothing(@TempDir Path tmp) {
        var data = org.evojoint.dataset.DatasetGenerator.generate(CONFIG.joint(), CONFIG.dataset());
        List<Double> sses = new ArrayList<>();

        TrainingSummary s = TrainingRun.run(CONFIG, data, null, 3, tmp.resolve("train"), false, (e, sse) -> {
            sses.add(sse);
            return true;
        });

        assertThat(sses).hasSize(s.trajectory().length);
        for (int e = 0; e < sses.size(); e++) {
            assertThat(sses.get(e)).isEqualTo(s.trajectory()[e]);
        }
        Path dir = tmp.resolve("cancelled");
        assertThatThrownBy(() -> TrainingRun.run(CONFIG, data, null, 3, dir, false, (e, sse) -> e < 2))
                .isInstanceOf(java.util.concurrent.CancellationException.class).hasMessageContaining("2 epochs");
        assertThat(dir.resolve(TrainingRun.NET)).doesNotExist();
    }
}
