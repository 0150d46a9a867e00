package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.RunControl;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Pausing, resuming and stopping a run from another thread change nothing in its result. */
class RunControlTest {

    private static final RunConfig CONFIG = TinyRuns.config(51, "\"elitism\": 1, \"generations\": 3");
    /** Every network trains its whole budget of 1500 epochs: a generation takes a while. */
    private static final int BUDGET = 1500;
    private static final RunConfig LONG = TinyRuns.config(52, "\"generations\": 3, \"evolveEpochs\": false",
            "\"maxEpochs\": " + BUDGET + ", \"stopError\": 0");

    private final ExecutorService caller = Executors.newSingleThreadExecutor();

    @AfterEach
    void shutdown() {
        caller.shutdownNow();
    }

    @Test
    void aPausedAndResumedRunEqualsAnUninterruptedOne(@TempDir Path tmp) throws Exception {
        EvolutionResult whole;
        String wholeState;
        try (EvolutionRun run = EvolutionRun.create(CONFIG, tmp.resolve("whole"), false)) {
            whole = run.run(2, EvolutionListener.NONE);
            wholeState = TinyRuns.fingerprint(run.checkpoint());
        }
        RunControl control = new RunControl();
        CountDownLatch paused = new CountDownLatch(1);
        List<String> events = new CopyOnWriteArrayList<>();
        EvolutionListener l = new EvolutionListener() {
            @Override
            public void generationStarted(int generation, int generations) {
                events.add("started " + generation);
            }

            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                events.add("completed " + g.number());
                if (g.number() == 0) {
                    control.pause();
                }
            }

            @Override
            public void paused(int generation) {
                events.add("paused " + generation);
                paused.countDown();
            }

            @Override
            public void resumed(int generation) {
                events.add("resumed " + generation);
            }
        };
        try (EvolutionRun run = EvolutionRun.create(CONFIG, tmp.resolve("paused"), false)) {
            Future<EvolutionResult> f = caller.submit(() -> run.run(2, l, control));
            assertThat(paused.await(60, TimeUnit.SECONDS)).isTrue();
            // the engine waits: nothing starts until resume (a short look; the order of events proves the rest)
            Thread.sleep(50);
            assertThat(events).containsExactly("started 0", "completed 0", "paused 0");
            assertThat(control.isPauseRequested()).isTrue();

            control.resume();
            EvolutionResult r = f.get(60, TimeUnit.SECONDS);

            assertThat(events).containsExactly("started 0", "completed 0", "paused 0", "resumed 0", "started 1",
                    "completed 1", "started 2", "completed 2");
            assertThat(r.completed()).isTrue();
            assertSameResult(r, whole);
            assertThat(TinyRuns.fingerprint(run.checkpoint())).isEqualTo(wholeState);
        }
    }

    @Test
    void aStopDuringAGenerationReturnsAtOnceAndTheRunResumesToTheUninterruptedResult(@TempDir Path tmp)
            throws Exception {
        RunControl control = new RunControl();
        CountDownLatch training = new CountDownLatch(1);
        AtomicInteger maxEpochInGeneration1 = new AtomicInteger(-1), evaluatedInGeneration1 = new AtomicInteger();
        List<Integer> stopped = new CopyOnWriteArrayList<>(), completed = new CopyOnWriteArrayList<>();
        EvolutionListener l = new EvolutionListener() {
            @Override
            public void trainingEpoch(int generation, int index, int epoch, double sse) {
                if (generation == 1) {
                    maxEpochInGeneration1.accumulateAndGet(epoch, Math::max);
                    if (epoch == 10) {
                        training.countDown();
                    }
                }
            }

            @Override
            public void individualEvaluated(int generation, int done, int total) {
                if (generation == 1) {
                    evaluatedInGeneration1.incrementAndGet();
                }
            }

            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                completed.add(g.number());
            }

            @Override
            public void stopped(int lastCompleted) {
                stopped.add(lastCompleted);
            }
        };
        Path dir = tmp.resolve("stopped");
        try (EvolutionRun run = EvolutionRun.create(LONG, dir, false)) {
            Future<EvolutionResult> f = caller.submit(() -> run.run(2, l, control));
            assertThat(training.await(120, TimeUnit.SECONDS)).isTrue();

            control.stop();
            EvolutionResult r = f.get(60, TimeUnit.SECONDS);

            // it returned while every training of generation 1 was far from its budget: nothing of it finished
            assertThat(maxEpochInGeneration1.get()).isLessThan(BUDGET);
            assertThat(evaluatedInGeneration1.get()).isZero();
            assertThat(completed).containsExactly(0);
            assertThat(stopped).containsExactly(0);
            assertThat(r.completed()).isFalse();
            assertThat(r.generations()).isEqualTo(1);
            assertThat(run.checkpoint().generation()).isZero();
            assertThat(run.isComplete()).isFalse();
            assertThat(dir.resolve(EvolutionRun.SUMMARY)).doesNotExist();

            // in the same process, with a new control, it continues to what an uninterrupted run gives
            EvolutionResult resumed = run.run(1, EvolutionListener.NONE, new RunControl());

            EvolutionResult whole = EvolutionRunResumeTest.evolve(LONG, tmp.resolve("whole"), 2);
            assertThat(resumed.completed()).isTrue();
            assertSameResult(resumed, whole);
        }
    }

    @Test
    void aStopWhilePausedEndsTheRunWithoutResuming(@TempDir Path tmp) throws Exception {
        RunControl control = new RunControl();
        List<String> events = new CopyOnWriteArrayList<>();
        EvolutionListener l = new EvolutionListener() {
            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                events.add("completed " + g.number());
                if (g.number() == 1) {
                    control.pause();
                }
            }

            @Override
            public void paused(int generation) {
                events.add("paused " + generation);
                control.stop(); // from the listener: a GUI's stop button pressed during the pause
            }

            @Override
            public void resumed(int generation) {
                events.add("resumed " + generation);
            }

            @Override
            public void stopped(int lastCompleted) {
                events.add("stopped " + lastCompleted);
            }
        };
        try (EvolutionRun run = EvolutionRun.create(CONFIG, tmp.resolve("run"), false)) {
            EvolutionResult r = run.run(1, l, control);

            assertThat(events).containsExactly("completed 0", "completed 1", "paused 1", "stopped 1");
            assertThat(r.completed()).isFalse();
            assertThat(r.generations()).isEqualTo(2);
            assertThat(run.checkpoint().generation()).isEqualTo(1);
            assertThat(control.isStopRequested()).isTrue();
            assertThat(control.isPauseRequested()).isFalse();
        }
    }

    @Test
    void aRunStoppedBeforeItsFirstGenerationHasNoResult(@TempDir Path tmp) throws Exception {
        RunControl control = new RunControl();
        control.stop();
        try (EvolutionRun run = EvolutionRun.create(CONFIG, tmp.resolve("run"), false)) {
            assertThatThrownBy(() -> run.run(1, EvolutionListener.NONE, control))
                    .isInstanceOf(CancellationException.class);
            assertThat(run.checkpoint()).isNull();
            assertThat(run.run(1, EvolutionListener.NONE).completed()).isTrue();
        }
    }

    @Test
    void resultsDoNotDependOnTheThreadCount(@TempDir Path tmp) throws Exception {
        EvolutionResult one = EvolutionRunResumeTest.evolve(CONFIG, tmp.resolve("one"), 1);
        EvolutionResult three = EvolutionRunResumeTest.evolve(CONFIG, tmp.resolve("three"), 3);

        assertThat(three.threads()).isEqualTo(3);
        assertSameResult(three, one);
    }

    static void assertSameResult(EvolutionResult a, EvolutionResult b) {
        assertThat(a.genome()).isEqualTo(b.genome());
        assertThat(a.network()).isEqualTo(b.network());
        assertThat(Double.doubleToRawLongBits(a.fitness())).isEqualTo(Double.doubleToRawLongBits(b.fitness()));
        assertThat(a.bestGeneration()).isEqualTo(b.bestGeneration());
        assertThat(a.generations()).isEqualTo(b.generations());
        assertThat(a.metrics()).isEqualTo(b.metrics());
        assertThat(List.of(a.hidden(), a.links(), a.epochs(), a.epochBudget()))
                .isEqualTo(List.of(b.hidden(), b.links(), b.epochs(), b.epochBudget()));
    }
}
