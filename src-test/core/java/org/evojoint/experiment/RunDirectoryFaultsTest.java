package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowable;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Faults of run directories: two writers, leftovers of a kill -9, altered checkpoints and datasets. */
class RunDirectoryFaultsTest {

    private static final RunConfig CONFIG = TinyRuns.config(71, "\"generations\": 3");

    /** Fails the run once generation {@code at} is checkpointed, as a crash would. */
    private static EvolutionListener crashAfter(int at) {
        return new EvolutionListener() {
            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                if (g.number() == at) {
                    throw new IllegalStateException("simulated crash");
                }
            }
        };
    }

    private static Path crashedRun(Path dir) {
        try (EvolutionRun run = EvolutionRun.create(CONFIG, dir, false)) {
            catchThrowable(() -> run.run(1, crashAfter(0)));
        }
        return dir;
    }

    @Test
    void aSecondWriterInTheSameProcessIsRefusedAndTheFirstIsUndisturbed(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("run");
        try (EvolutionRun first = EvolutionRun.create(CONFIG, dir, false)) {
            byte[] config = Files.readAllBytes(dir.resolve(EvolutionRun.CONFIG));

            for (Throwable t : List.of(catchThrowable(() -> EvolutionRun.create(TinyRuns.config(72, ""), dir, true)),
                    catchThrowable(() -> EvolutionRun.open(dir)))) {
                assertThat(t).isInstanceOf(RunDirectory.LockedException.class)
                        .hasMessageContaining(dir.toString()).hasMessageContaining("in use")
                        .hasMessageNotContaining("\n");
            }

            assertThat(Files.readAllBytes(dir.resolve(EvolutionRun.CONFIG))).isEqualTo(config);
            assertThat(first.run(1, EvolutionListener.NONE).completed()).isTrue();
        }
        // released on close
        try (EvolutionRun again = EvolutionRun.open(dir)) {
            assertThat(again.isComplete()).isTrue();
        }
    }

    @Test
    void aSecondWriterInAnotherProcessIsRefused(@TempDir Path tmp) throws Exception {
        Path dir = crashedRun(tmp.resolve("run"));
        Process holder = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
                System.getProperty("java.class.path"), LockHolder.class.getName(), dir.toString())
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        try {
            BufferedReader out = new BufferedReader(new InputStreamReader(holder.getInputStream(),
                    StandardCharsets.UTF_8));
            assertThat(out.readLine()).isEqualTo("locked");

            assertThatThrownBy(() -> EvolutionRun.open(dir)).isInstanceOf(RunDirectory.LockedException.class)
                    .hasMessageContaining("another evojoint process (process " + holder.pid() + ")")
                    .hasMessageNotContaining("\n");
            assertThatThrownBy(() -> EvolutionRun.create(CONFIG, dir, true))
                    .isInstanceOf(RunDirectory.LockedException.class);
            assertThat(dir.resolve(EvolutionRun.CHECKPOINT)).exists();
        } finally {
            holder.getOutputStream().close();
            assertThat(holder.waitFor(30, TimeUnit.SECONDS)).isTrue();
        }
        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThat(run.checkpoint().generation()).isZero();
        }
    }

    @Test
    void temporaryFilesOfInterruptedWritesAreRemovedOnTheNextOpenAndNothingElse(@TempDir Path tmp) throws Exception {
        Path dir = crashedRun(tmp.resolve("run"));
        List<String> leftovers = List.of(".checkpoint.json.3f9a0k2l1x.tmp", ".generations.csv.zz.tmp",
                ".summary.json.1.tmp");
        List<String> kept = List.of(".notes.txt.3f9a0k2l1x.tmp", ".checkpoint.json.tmp", "checkpoint.json.1.tmp",
                ".checkpoint.json.UPPER.tmp", ".checkpoint.json.1.tmp.bak", "mine.txt");
        for (String f : leftovers) {
            Files.writeString(dir.resolve(f), "{ half a file");
        }
        for (String f : kept) {
            Files.writeString(dir.resolve(f), "keep");
        }

        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThat(run.removedTemporaryFiles()).extracting(p -> p.getFileName().toString())
                    .containsExactlyInAnyOrderElementsOf(leftovers);
            for (String f : leftovers) {
                assertThat(dir.resolve(f)).doesNotExist();
            }
            for (String f : kept) {
                assertThat(dir.resolve(f)).hasContent("keep");
            }
            assertThat(run.run(1, EvolutionListener.NONE).completed()).isTrue();
        }
        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThat(run.removedTemporaryFiles()).isEmpty();
        }
    }

    @Test
    void anAlteredCheckpointIsRefusedNamingTheFile(@TempDir Path tmp) throws Exception {
        Path dir = crashedRun(tmp.resolve("run"));
        Path cp = dir.resolve(EvolutionRun.CHECKPOINT);
        ObjectNode root = (ObjectNode) Json.readTree(cp);
        // well-formed and plausible: a fitter first individual would change what the GA selects
        ((ObjectNode) root.get("population").get(0)).put("fitness", 0.999);
        Files.writeString(cp, Json.write(root));

        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThatThrownBy(() -> run.run(1, EvolutionListener.NONE)).isInstanceOf(InputFileException.class)
                    .hasMessageStartingWith(cp.toString()).hasMessageContaining("checksum")
                    .hasMessageNotContaining("\n");
            assertThatThrownBy(() -> RunView.read(dir)).isInstanceOf(InputFileException.class)
                    .hasMessageContaining("checksum");
        }
    }

    @Test
    void theRunsDatasetIsWrittenReadBackAndCheckedAgainstTheCheckpoint(@TempDir Path tmp) throws Exception {
        Path dir = crashedRun(tmp.resolve("run"));
        Path csv = dir.resolve(EvolutionRun.DATASET);
        var generated = DatasetGenerator.generate(CONFIG.joint(), CONFIG.dataset());
        assertThat(DatasetCsv.read(csv)).isEqualTo(new org.evojoint.dataset.Dataset(
                java.util.Map.of(org.evojoint.dataset.Split.TRAIN, generated.train(),
                        org.evojoint.dataset.Split.VALIDATION, generated.validation(),
                        org.evojoint.dataset.Split.TEST, generated.test()), java.util.Map.of()));
        byte[] original = Files.readAllBytes(csv);

        // edited: one target digit changed
        String text = Files.readString(csv);
        int at = text.indexOf('\n', text.indexOf('\n') + 1) - 3;
        char c = text.charAt(at);
        Files.writeString(csv, text.substring(0, at) + (c == '1' ? '2' : '1') + text.substring(at + 1));
        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThatThrownBy(() -> run.run(1, EvolutionListener.NONE)).isInstanceOf(InputFileException.class)
                    .hasMessageStartingWith(csv.toString()).hasMessageContaining("is not the dataset")
                    .hasMessageNotContaining("\n");
        }

        // missing: generated again, checked against the checkpoint's digest, and written back
        Files.delete(csv);
        EvolutionResult resumed;
        try (EvolutionRun run = EvolutionRun.open(dir)) {
            resumed = run.run(1, EvolutionListener.NONE);
        }
        assertThat(Files.readAllBytes(csv)).isEqualTo(original);
        EvolutionResult whole = EvolutionRunResumeTest.evolve(CONFIG, tmp.resolve("whole"), 1);
        RunControlTest.assertSameResult(resumed, whole);
    }

    @Test
    void aViewFollowsARunWhileItIsWrittenAndGivesItsResultAtTheEnd(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("run");
        List<Integer> seen = new java.util.ArrayList<>();
        EvolutionResult result;
        try (EvolutionRun run = EvolutionRun.create(CONFIG, dir, false)) {
            RunView before = RunView.read(dir);
            assertThat(before.completedGenerations()).isZero();
            assertThat(before.history()).isEmpty();
            assertThat(before.lastGeneration()).isEmpty();
            assertThat(before.result()).isEmpty();
            result = run.run(1, new EvolutionListener() {
                @Override
                public void generationCompleted(Generation g, EvolutionState state) {
                    // the writer holds the lock; the view needs none and sees the checkpoint just written
                    RunView v = RunView.read(dir);
                    seen.add(v.completedGenerations());
                    assertThat(v.history()).isEqualTo(state.history());
                    assertThat(v.lastGeneration().orElseThrow()).isEqualTo(g);
                    assertThat(v.best().orElseThrow().genome()).isEqualTo(state.best().genome());
                    assertThat(v.isComplete()).isFalse();
                }
            });
        }

        assertThat(seen).containsExactly(1, 2, 3);
        RunView after = RunView.read(dir);
        assertThat(after.isComplete()).isTrue();
        assertThat(after.config()).isEqualTo(CONFIG);
        EvolutionResult fromView = after.result().orElseThrow();
        assertThat(fromView).isEqualTo(result);
        assertThat(Json.write(ResultJson.summary(fromView)))
                .isEqualTo(Files.readString(dir.resolve(EvolutionRun.SUMMARY)));
    }
}
