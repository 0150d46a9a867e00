package org.evojoint.gui.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Opening and following run directories written elsewhere, and turning a table row into a member and a net. */
class RunFollowingTest {

    @TempDir
    Path tmp;

    private final ManualTicker ticker = new ManualTicker();

    private RunViewModel model() {
        return new RunViewModel(UiThread.sameThread(), Background.inline(), ticker);
    }

    private static EvolutionResult cliRun(RunConfig config, Path dir) throws InterruptedException {
        try (EvolutionRun run = EvolutionRun.create(config, dir, false)) {
            return run.run(1, EvolutionListener.NONE);
        }
    }

    @Test
    void aCompleteCliRunOpensWithItsSeriesAndLastGeneration() throws Exception {
        Path dir = tmp.resolve("cli");
        EvolutionResult r = cliRun(TinyConfigs.generations(3), dir);
        RunViewModel vm = model();

        assertThat(vm.open(dir)).isTrue();

        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(vm.errorProperty().get()).isEmpty();
        assertThat(vm.getSeries()).extracting(GenerationPoint::generation).containsExactly(0, 1, 2);
        assertThat(vm.getSeries().stream().mapToDouble(GenerationPoint::bestFitness).max().orElseThrow())
                .isEqualTo(r.fitness());
        assertThat(vm.getMembers()).hasSize(4).extracting(MemberRow::rank).containsExactly(1, 2, 3, 4);
        assertThat(vm.currentGenerationProperty().get().number()).isEqualTo(2);
        assertThat(vm.generationsProperty().get()).isEqualTo(3);
        assertThat(vm.progressProperty().get()).isEqualTo(1.0);
        assertThat(vm.progressTextProperty().get()).isEqualTo("3 of 3 generations completed");
        assertThat(vm.etaProperty().get()).isEmpty();
        assertThat(vm.canContinueProperty().get()).isFalse();
        assertThat(ticker.scheduled()).isZero(); // nothing left to follow
    }

    @Test
    void theSameRunViewedHereAndRunHereShowsTheSameNumbers() throws Exception {
        RunConfig config = TinyConfigs.generations(2);
        RunViewModel ran = model();
        ran.start(config, tmp.resolve("gui"), 1);
        RunViewModel opened = model();

        opened.open(tmp.resolve("gui"));

        assertThat(opened.getSeries()).isEqualTo(ran.getSeries());
        assertThat(opened.getMembers()).isEqualTo(ran.getMembers());
    }

    @Test
    void aRunBeingWrittenIsFollowedToItsLastGeneration() throws Exception {
        RunConfig config = TinyConfigs.generations(4);
        Path dir = tmp.resolve("live");
        RunControl control = new RunControl();
        control.pause(); // holds the run after its first generation until the view has seen it
        EvolutionRun run = EvolutionRun.create(config, dir, false);
        CompletableFuture<EvolutionResult> cli = CompletableFuture.supplyAsync(() -> {
            try (run) {
                return run.run(1, EvolutionListener.NONE, control);
            } catch (InterruptedException e) {
                throw new IllegalStateException(e);
            }
        });
        RunViewModel vm = model();
        assertThat(Files.exists(dir.resolve(EvolutionRun.CONFIG))).isTrue(); // create() wrote it

        vm.open(dir);
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);
        assertThat(ticker.periods()).containsExactly(Duration.ofSeconds(1));
        while (vm.getSeries().isEmpty()) {
            Thread.sleep(20);
            ticker.tick();
        }
        assertThat(vm.getSeries()).hasSize(1);
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);
        assertThat(vm.progressTextProperty().get()).isEqualTo("1 of 4 generations completed");
        assertThat(vm.continueRun(dir, 1)).isFalse(); // the other run holds the lock: still followed, with why
        assertThat(vm.errorProperty().get()).contains(dir.toString()).contains("in use by another run");
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);

        control.resume();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
        while (vm.getState() == RunState.FOLLOWING && System.nanoTime() < deadline) {
            Thread.sleep(20);
            ticker.tick();
        }

        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(vm.getSeries()).extracting(GenerationPoint::generation).containsExactly(0, 1, 2, 3);
        assertThat(vm.getSeries().stream().mapToDouble(GenerationPoint::bestFitness).max().orElseThrow())
                .isEqualTo(cli.get(60, TimeUnit.SECONDS).fitness());
        assertThat(vm.currentGenerationProperty().get().number()).isEqualTo(3);
        assertThat(ticker.scheduled()).isZero();
    }

    @Test
    void aStoppedCliRunIsFollowedAndContinuedHere() throws Exception {
        RunConfig config = TinyConfigs.generations(3);
        Path dir = tmp.resolve("stopped");
        RunControl control = new RunControl();
        try (EvolutionRun run = EvolutionRun.create(config, dir, false)) {
            run.run(1, new EvolutionListener() {
                @Override
                public void generationCompleted(org.evojoint.evolution.Generation g,
                                                org.evojoint.evolution.EvolutionState s) {
                    control.stop();
                }
            }, control);
        }
        RunViewModel vm = model();
        vm.open(dir);
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);
        assertThat(vm.getSeries()).hasSize(1);
        assertThat(vm.canContinueProperty().get()).isTrue();

        assertThat(vm.continueRun(dir, 1)).isTrue();

        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(vm.getSeries()).hasSize(3);
        assertThat(ticker.scheduled()).isZero();
        assertThat(Files.exists(dir.resolve(EvolutionRun.BEST_NET))).isTrue();
    }

    @Test
    void whatIsNoRunFailsInOneLine() throws Exception {
        RunViewModel vm = model();
        Path plain = Files.createDirectories(tmp.resolve("plain"));

        vm.open(plain);

        assertThat(vm.getState()).isEqualTo(RunState.FAILED);
        assertThat(vm.errorProperty().get()).isEqualTo(plain + ": is not a run directory (it has no config.json)")
                .doesNotContain("\n");
        assertThat(ticker.scheduled()).isZero();
        assertThat(vm.canStartProperty().get()).isTrue();
    }

    @Test
    void startingARunStopsFollowing() throws Exception {
        RunConfig config = TinyConfigs.generations(3);
        Path dir = tmp.resolve("stopped");
        try (EvolutionRun run = EvolutionRun.create(config, dir, false)) {
            RunControl control = new RunControl();
            control.stop();
            try {
                run.run(1, EvolutionListener.NONE, control);
            } catch (java.util.concurrent.CancellationException expected) {
                // stopped before its first generation: config.json and dataset.csv only
            }
        }
        RunViewModel vm = model();
        vm.open(dir);
        assertThat(vm.getState()).isEqualTo(RunState.FOLLOWING);
        assertThat(vm.getSeries()).isEmpty();
        assertThat(ticker.scheduled()).isOne();

        vm.start(TinyConfigs.generations(2), tmp.resolve("new"), 1);

        assertThat(ticker.scheduled()).isZero();
        assertThat(vm.getState()).isEqualTo(RunState.COMPLETED);
        assertThat(vm.directoryProperty().get()).isEqualTo(tmp.resolve("new"));
        assertThat(vm.getSeries()).hasSize(2);
    }

    @Test
    void aSelectedRowBecomesTheMemberAndANetFileAsTheRunWritesIt() throws Exception {
        RunConfig config = TinyConfigs.generations(2);
        RunViewModel vm = model();
        vm.start(config, tmp.resolve("run"), 1);
        MemberRow best = vm.getMembers().get(0);
        MemberRow third = vm.getMembers().get(2);

        var member = vm.shownMember(third).orElseThrow();
        var net = vm.shownNet(third).orElseThrow();

        assertThat(member.generation()).isEqualTo(1);
        assertThat(member.rank()).isEqualTo(3);
        assertThat(member.member().index()).isEqualTo(third.index());
        assertThat(member.member().fitness()).isEqualTo(third.fitness());
        assertThat(member.layout().length()).isEqualTo(member.member().genome().length());
        assertThat(net.label()).isEqualTo("generation 1, rank 3");
        assertThat(net.sourceFile()).isEmpty();
        assertThat(net.net().provenance().get("rank").asInt()).isEqualTo(3);
        assertThat(net.net().provenance().get("generation").asInt()).isEqualTo(1);
        assertThat(net.net().provenance().get("fitness").asDouble()).isEqualTo(third.fitness());

        // a one-generation run's fittest is the run's best: its net is the one the run wrote, bit for bit
        RunViewModel single = model();
        single.start(TinyConfigs.generations(1), tmp.resolve("single"), 1);
        NetFile written = NetFile.read(tmp.resolve("single").resolve(EvolutionRun.BEST_NET));
        NetFile shown = single.shownNet(single.getMembers().get(0)).orElseThrow().net();
        assertThat(shown.network()).isEqualTo(written.network());
        assertThat(shown.target()).isEqualTo(written.target());
        assertThat(shown.inputMode()).isEqualTo(written.inputMode());
        assertThat(shown.limbAxis()).isEqualTo(written.limbAxis());
        assertThat(shown.constraint()).isEqualTo(written.constraint());
        assertThat(shown.provenance().get("config").toString())
                .isEqualTo(written.provenance().get("config").toString());
        assertThat(shown.provenance().get("fitness").asDouble())
                .isEqualTo(written.provenance().get("fitness").asDouble());
        assertThat(vm.shownMember(new MemberRow(1, 0, 0, 0, 0, 0, 0, 0))).isEmpty(); // not a row of the table
    }
}
