package org.evojoint.gui.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

import javafx.collections.ListChangeListener;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The run view model without a toolkit: same-thread UI, inline or real background. */
class RunViewModelTest {

    @TempDir
    Path tmp;

    private static RunViewModel inline() {
        return new RunViewModel(new SerialUi(), Background.inline());
    }

    @Test
    void aTwoGenerationRunFillsTheSeriesTheTableAndTheCurve() throws Exception {
        RunViewModel vm = inline();
        RunConfig config = TinyConfigs.generations(2);
        List<RunState> states = new ArrayList<>();
        vm.stateProperty().addListener((o, a, b) -> states.add(b));
        List<String> etasInGeneration1 = new ArrayList<>();
        vm.individualsDoneProperty().addListener((o, a, b) -> {
            if (vm.generationProperty().get() == 1 && b.intValue() > 0) {
                etasInGeneration1.add(vm.etaProperty().get());
            }
        });

        assertThat(vm.start(config, tmp.resolve("run"), 1)).isTrue();

        assertThat(states).containsExactly(RunState.RUNNING, RunState.COMPLETED);
        assertThat(vm.errorProperty().get()).isEmpty();
        assertThat(vm.getSeries()).extracting(GenerationPoint::generation).containsExactly(0, 1);
        assertThat(vm.getMembers()).hasSize(4);
        assertThat(vm.getMembers()).extracting(MemberRow::rank).containsExactly(1, 2, 3, 4);
        assertThat(vm.getMembers()).extracting(MemberRow::fitness).isSortedAccordingTo((a, b) -> Double.compare(b, a));
        assertThat(vm.getMembers()).extracting(MemberRow::index).containsExactlyInAnyOrder(0, 1, 2, 3);
        MemberRow best = vm.getMembers().get(0);
        GenerationPoint last = vm.getSeries().get(1);
        assertThat(best.fitness()).isEqualTo(last.bestFitness());
        assertThat(best.validationMse()).isEqualTo(last.bestValidationMse());
        assertThat(last.meanFitness()).isLessThanOrEqualTo(last.bestFitness());
        assertThat(vm.getTrainingCurve()).isNotEmpty();
        assertThat(vm.getTrainingCurve().get(0).epoch()).isZero();
        assertThat(vm.getTrainingCurve()).extracting(EpochPoint::epoch)
                .isEqualTo(range(vm.getTrainingCurve().size()));
        assertThat(vm.generationProperty().get()).isEqualTo(1);
        assertThat(vm.individualsTotalProperty().get()).isEqualTo(4);
        assertThat(vm.etaProperty().get()).isEmpty();
        assertThat(etasInGeneration1).hasSize(4).allMatch(e -> e.startsWith("about ") && e.endsWith(" left"));
        assertThat(vm.canStartProperty().get()).isTrue();
        assertThat(vm.canStopProperty().get()).isFalse();

        try (EvolutionRun reference = EvolutionRun.create(config, tmp.resolve("cli"), false)) {
            EvolutionResult r = reference.run(1, EvolutionListener.NONE);
            assertThat(last.bestFitness()).isLessThanOrEqualTo(r.fitness());
            assertThat(Math.max(vm.getSeries().get(0).bestFitness(), last.bestFitness())).isEqualTo(r.fitness());
        }
        assertThat(Files.exists(tmp.resolve("run").resolve(EvolutionRun.BEST_NET))).isTrue();
    }

    @Test
    void pauseThenResumeEndsAsAnUninterruptedRun() throws Exception {
        RunConfig config = TinyConfigs.generations(3);
        RunViewModel plain = inline();
        plain.start(config, tmp.resolve("plain"), 1);

        RunViewModel vm = inline();
        List<RunState> states = new ArrayList<>();
        vm.stateProperty().addListener((o, a, b) -> {
            states.add(b);
            if (b == RunState.PAUSED) {
                assertThat(vm.canResumeProperty().get()).isTrue();
                assertThat(vm.pause()).isFalse();
                assertThat(vm.resume()).isTrue();
            }
        });
        vm.getSeries().addListener((ListChangeListener<GenerationPoint>) ch -> {
            if (vm.getSeries().size() == 1) {
                assertThat(vm.pause()).isTrue();
            }
        });
        vm.start(config, tmp.resolve("paused"), 2);

        assertThat(states).containsExactly(RunState.RUNNING, RunState.PAUSING, RunState.PAUSED, RunState.RUNNING,
                RunState.COMPLETED);
        assertThat(vm.getSeries()).isEqualTo(plain.getSeries()); // points carry no wall times
        assertThat(vm.getMembers()).isEqualTo(plain.getMembers());
    }

    @Test
    void stopLeavesARunDirectoryThatResumesToTheUninterruptedResult() throws Exception {
        RunConfig config = TinyConfigs.generations(3);
        RunViewModel plain = inline();
        plain.start(config, tmp.resolve("plain"), 1);

        RunViewModel vm = inline();
        vm.getSeries().addListener((ListChangeListener<GenerationPoint>) ch -> {
            if (vm.getSeries().size() == 1) {
                assertThat(vm.stop()).isTrue();
                assertThat(vm.getState()).isEqualTo(RunState.STOPPING);
            }
        });
        Path dir = tmp.resolve("stopped");
        vm.start(config, dir, 1);

        assertThat(vm.getState()).isEqualTo(RunState.STOPPED);
        assertThat(vm.getSeries()).hasSize(1);
        assertThat(Files.exists(dir.resolve(EvolutionRun.BEST_NET))).isFalse();
        try (EvolutionRun resumed = EvolutionRun.open(dir)) {
            assertThat(resumed.checkpoint().generation()).isZero();
            EvolutionResult r = resumed.run(1, EvolutionListener.NONE);
            assertThat(r.completed()).isTrue();
            assertThat(r.fitness()).isEqualTo(plain.getSeries().stream().mapToDouble(GenerationPoint::bestFitness)
                    .max().orElseThrow());
        }
    }

    @Test
    void aStoppedRunContinuesHereWithItsSavedGenerationsShown() {
        RunConfig config = TinyConfigs.generations(3);
        RunViewModel plain = inline();
        plain.start(config, tmp.resolve("plain"), 1);
        RunViewModel vm = inline();
        ListChangeListener<GenerationPoint> stopper = ch -> {
            if (vm.getSeries().size() == 1) {
                vm.stop();
            }
        };
        vm.getSeries().addListener(stopper);
        Path dir = tmp.resolve("stopped");
        vm.start(config, dir, 1);
        vm.getSeries().removeListener(stopper);
        List<Integer> firstShown = new ArrayList<>();
        vm.getSeries().addListener((ListChangeListener<GenerationPoint>) ch -> {
            if (firstShown.isEmpty() && !vm.getSeries().isEmpty()) { // after the clearing at the start
                firstShown.add(vm.getSeries().size());
            }
        });

        List<Boolean> memberShown = new ArrayList<>();
        vm.getMembers().addListener((ListChangeListener<MemberRow>) ch -> {
            if (memberShown.isEmpty() && !vm.getMembers().isEmpty()) { // the checkpoint's rows, as a view sees them
                memberShown.add(vm.shownMember(vm.getMembers().get(0)).isPresent());
            }
        });

        assertThat(vm.continueRun(dir, 2)).isTrue();

        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(firstShown).containsExactly(1); // the checkpoint's generation, before the run continues
        assertThat(memberShown).containsExactly(true);
        assertThat(vm.getSeries()).isEqualTo(plain.getSeries());
        assertThat(vm.getMembers()).isEqualTo(plain.getMembers());
        assertThat(Files.exists(dir.resolve(EvolutionRun.BEST_NET))).isTrue();
    }

    @Test
    void continuingWhatIsNoRunFailsWithTheCliMessage() {
        RunViewModel vm = inline();
        Path missing = tmp.resolve("missing");

        vm.continueRun(missing, 1);

        assertThat(vm.getState()).isEqualTo(RunState.FAILED);
        assertThat(vm.errorProperty().get()).contains(missing.toString()).contains("no such run directory");
    }

    @Test
    void aPausedRunCanBeStopped() {
        RunViewModel vm = inline();
        List<RunState> states = new ArrayList<>();
        vm.stateProperty().addListener((o, a, b) -> {
            states.add(b);
            if (b == RunState.PAUSED) {
                assertThat(vm.canStopProperty().get()).isTrue();
                assertThat(vm.stop()).isTrue();
            }
        });
        vm.getSeries().addListener((ListChangeListener<GenerationPoint>) ch -> {
            if (vm.getSeries().size() == 1) {
                vm.pause();
            }
        });

        vm.start(TinyConfigs.generations(3), tmp.resolve("run"), 1);

        assertThat(states).containsExactly(RunState.RUNNING, RunState.PAUSING, RunState.PAUSED, RunState.STOPPING,
                RunState.STOPPED);
        assertThat(vm.getSeries()).hasSize(1);
        assertThat(vm.etaProperty().get()).isEmpty();
    }

    @Test
    void illegalTransitionsAreRefusedAndChangeNothing() {
        RunViewModel vm = inline();
        assertThat(vm.pause()).isFalse();
        assertThat(vm.resume()).isFalse();
        assertThat(vm.stop()).isFalse();
        assertThat(vm.getState()).isEqualTo(RunState.IDLE);
        assertThat(vm.canStartProperty().get()).isTrue();
        assertThat(vm.canPauseProperty().get()).isFalse();
        assertThatThrownBy(() -> vm.start(TinyConfigs.generations(2), tmp, 0))
                .isInstanceOf(IllegalArgumentException.class);

        List<Boolean> refused = new ArrayList<>();
        vm.stateProperty().addListener((o, a, b) -> {
            if (b == RunState.RUNNING && refused.isEmpty()) {
                refused.add(vm.start(TinyConfigs.generations(2), tmp.resolve("other"), 1));
                refused.add(vm.resume());
                assertThat(vm.getState()).isEqualTo(RunState.RUNNING);
            }
        });
        vm.start(TinyConfigs.generations(2), tmp.resolve("run"), 1);
        assertThat(refused).containsExactly(false, false);
        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(Files.exists(tmp.resolve("other"))).isFalse();
        assertThat(vm.pause()).isFalse();
        assertThat(vm.stop()).isFalse();
        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
    }

    @Test
    void aDirectoryTheRunRefusesFailsWithTheCliMessage() throws Exception {
        Path dir = Files.createDirectories(tmp.resolve("busy"));
        Files.writeString(dir.resolve("notes.txt"), "mine");
        RunViewModel vm = inline();

        vm.start(TinyConfigs.generations(2), dir, 1);

        assertThat(vm.getState()).isEqualTo(RunState.FAILED);
        assertThat(vm.errorProperty().get()).isEqualTo(dir + " is not empty; pass --force to start a new run there"
                + " (or resume the run in it)");
        assertThat(vm.canStartProperty().get()).isTrue();
        assertThat(vm.getSeries()).isEmpty();
    }

    @Test
    void aRunOnARealBackgroundCompletes() throws Exception {
        RunViewModel vm = new RunViewModel(new SerialUi(), Background.daemonPool());
        CountDownLatch done = new CountDownLatch(1);
        vm.stateProperty().addListener((o, a, b) -> {
            if (!b.isActive()) {
                done.countDown();
            }
        });
        assertThat(vm.start(TinyConfigs.generations(2), tmp.resolve("run"), 2)).isTrue();
        assertThat(done.await(60, TimeUnit.SECONDS)).isTrue();
        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(vm.getSeries()).hasSize(2);
    }

    private static List<Integer> range(int n) {
        List<Integer> l = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            l.add(i);
        }
        return l;
    }
}
