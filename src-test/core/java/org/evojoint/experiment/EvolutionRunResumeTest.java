package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowable;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.io.InputFileException;
import org.evojoint.io.OutputPathException;
import org.evojoint.io.Json;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A run interrupted after any generation resumes to exactly the files an uninterrupted run leaves. */
class EvolutionRunResumeTest {

    private static final RunConfig CONFIG = TinyRuns.config(31, "\"elitism\": 1, \"lamarckian\": true");

    /** Fails the run once generation {@code at} is checkpointed. */
    private static EvolutionListener crashAfter(int at) {
        return new EvolutionListener() {
            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                if (state.generation() == at) {
                    throw new IllegalStateException("simulated crash after generation " + at);
                }
            }
        };
    }

    @Test
    void crashedAndResumedRunEqualsAnUninterruptedOne(@TempDir Path tmp) throws Exception {
        Path whole = tmp.resolve("whole"), crashed = tmp.resolve("crashed");
        evolve(CONFIG, whole, 1);
        Throwable t;
        try (EvolutionRun first = EvolutionRun.create(CONFIG, crashed, false)) {
            t = catchThrowable(() -> first.run(2, crashAfter(1)));
            assertThat(first.isComplete()).isFalse();
        }

        assertThat(t).hasMessageContaining("simulated crash");
        assertThat(crashed.resolve(EvolutionRun.BEST_NET)).doesNotExist();
        try (EvolutionRun reopened = EvolutionRun.open(crashed)) {
            assertThat(reopened.checkpoint().generation()).isEqualTo(1);
            assertThat(lines(crashed.resolve(EvolutionRun.GENERATIONS))).hasSize(1 + 2);

            reopened.run(3, EvolutionListener.NONE);
        }

        assertSameResults(whole, crashed);
    }

    @Test
    void interruptedAndResumedRunEqualsAnUninterruptedOne(@TempDir Path tmp) throws Exception {
        Path whole = tmp.resolve("whole"), stopped = tmp.resolve("stopped");
        evolve(CONFIG, whole, 2);
        EvolutionListener interrupter = new EvolutionListener() {
            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                if (state.generation() == 0) {
                    Thread.currentThread().interrupt();
                }
            }
        };

        Throwable t;
        try (EvolutionRun run = EvolutionRun.create(CONFIG, stopped, false)) {
            t = catchThrowable(() -> run.run(1, interrupter));
        }

        assertThat(t).isInstanceOf(InterruptedException.class);
        // like every method that throws InterruptedException, the run has consumed the interrupt
        assertThat(Thread.interrupted()).isFalse();
        try (EvolutionRun run = EvolutionRun.open(stopped)) {
            run.run(1, EvolutionListener.NONE);
        }
        assertSameResults(whole, stopped);
    }

    @Test
    void resumingACompletedCheckpointOnlyWritesTheResults(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("run");
        evolve(CONFIG, dir, 2);
        byte[] net = Files.readAllBytes(dir.resolve(EvolutionRun.BEST_NET));
        Files.delete(dir.resolve(EvolutionRun.BEST_NET));
        Files.delete(dir.resolve(EvolutionRun.SUMMARY));
        List<Integer> started = new ArrayList<>();

        try (EvolutionRun run = EvolutionRun.open(dir)) {
            run.run(1, new EvolutionListener() {
                @Override
                public void generationStarted(int generation, int generations) {
                    started.add(generation);
                }
            });
        }

        assertThat(started).isEmpty();
        assertThat(Files.readAllBytes(dir.resolve(EvolutionRun.BEST_NET))).isEqualTo(net);
    }

    @Test
    void aReformattedConfigStillResumesButAnEditedOneIsRefused(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("run");
        try (EvolutionRun run = EvolutionRun.create(CONFIG, dir, false)) {
            catchThrowable(() -> run.run(1, crashAfter(0)));
        }
        Path config = dir.resolve(EvolutionRun.CONFIG);
        JsonNode root = Json.readTree(config);
        // whitespace and key order do not matter: the digest is over the resolved configuration
        Files.writeString(config, Json.mapper().writeValueAsString(root));
        try (EvolutionRun reformatted = EvolutionRun.open(dir)) {
            assertThat(reformatted.checkpoint().generation()).isZero();
        }

        ((ObjectNode) root.get("evolution")).put("generations", 5);
        Files.writeString(config, Json.write(root));

        try (EvolutionRun edited = EvolutionRun.open(dir)) {
            assertThatThrownBy(edited::checkpoint).isInstanceOf(InputFileException.class)
                    .hasMessageStartingWith(dir.resolve(EvolutionRun.CHECKPOINT).toString())
                    .hasMessageContaining("different configuration").hasMessageNotContaining("\n");
            assertThatThrownBy(() -> edited.run(1, EvolutionListener.NONE)).isInstanceOf(InputFileException.class);
        }
    }

    @Test
    void aNonEmptyDirectoryIsRefusedUnlessForced(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("run");
        evolve(CONFIG, dir, 1);
        Files.writeString(dir.resolve("notes.txt"), "keep me");
        Files.writeString(dir.resolve("checkpoint.json.bak"), "mine too");

        assertThatThrownBy(() -> EvolutionRun.create(CONFIG, dir, false))
                .isInstanceOf(RunDirectory.NotEmptyException.class).hasMessageContaining("--force");
        Path other = tmp.resolve("other");
        Files.createDirectories(other);
        Files.writeString(other.resolve("x"), "");
        assertThatThrownBy(() -> EvolutionRun.create(CONFIG, other, false))
                .isInstanceOf(RunDirectory.NotEmptyException.class);

        EvolutionRun.create(TinyRuns.config(32, ""), dir, true).close();

        for (String f : List.of(EvolutionRun.CHECKPOINT, EvolutionRun.GENERATIONS, EvolutionRun.BEST_NET,
                EvolutionRun.SUMMARY)) {
            assertThat(dir.resolve(f)).as(f).doesNotExist();
        }
        assertThat(dir.resolve("notes.txt")).hasContent("keep me");
        assertThat(dir.resolve("checkpoint.json.bak")).hasContent("mine too");
        try (EvolutionRun run = EvolutionRun.open(dir)) {
            assertThat(run.config()).isEqualTo(TinyRuns.config(32, ""));
            assertThat(run.checkpoint()).isNull();
        }
    }

    @Test
    void anEmptyOrMissingDirectoryNeedsNoForce(@TempDir Path tmp) throws Exception {
        Path empty = tmp.resolve("empty");
        Files.createDirectories(empty);

        EvolutionRun.create(CONFIG, empty, false).close();
        EvolutionRun.create(CONFIG, tmp.resolve("a/b"), false).close();

        assertThat(empty.resolve(EvolutionRun.CONFIG)).exists();
        assertThat(tmp.resolve("a/b").resolve(EvolutionRun.CONFIG)).exists();
        Files.writeString(tmp.resolve("file"), "");
        // an output path of the wrong kind is a file-system error (exit code 4), as a file where its parent
        // directory should be is: not "bad input" (issue 6, fault 9)
        assertThatThrownBy(() -> EvolutionRun.create(CONFIG, tmp.resolve("file"), true))
                .isInstanceOf(OutputPathException.class).hasMessageContaining("exists and is not a directory");
        assertThatThrownBy(() -> EvolutionRun.create(CONFIG, tmp.resolve("file/sub"), true))
                .isInstanceOf(OutputPathException.class)
                .hasMessageContaining(tmp.resolve("file") + " is a file, not a directory");
        assertThatThrownBy(() -> EvolutionRun.open(tmp.resolve("nowhere"))).isInstanceOf(InputFileException.class);
    }

    /** A whole run in {@code dir}, closed. */
    static EvolutionResult evolve(RunConfig config, Path dir, int threads) throws InterruptedException {
        try (EvolutionRun run = EvolutionRun.create(config, dir, false)) {
            return run.run(threads, EvolutionListener.NONE);
        }
    }

    private static void assertSameResults(Path a, Path b) throws Exception {
        assertThat(Files.readAllBytes(b.resolve(EvolutionRun.BEST_NET)))
                .as("best-net.json byte for byte").isEqualTo(Files.readAllBytes(a.resolve(EvolutionRun.BEST_NET)));
        assertThat(Files.readAllBytes(b.resolve(EvolutionRun.CONFIG))).isEqualTo(Files.readAllBytes(a.resolve(EvolutionRun.CONFIG)));
        assertThat(withoutTimes(lines(b.resolve(EvolutionRun.GENERATIONS))))
                .isEqualTo(withoutTimes(lines(a.resolve(EvolutionRun.GENERATIONS))))
                .hasSize(1 + CONFIG.evolution().generations());
        ObjectNode ca = checkpointWithoutTimes(a), cb = checkpointWithoutTimes(b);
        assertThat(cb).isEqualTo(ca);
        assertThat(cb.get("generation").asInt()).isEqualTo(CONFIG.evolution().generations() - 1);
        ObjectNode sa = (ObjectNode) Json.readTree(a.resolve(EvolutionRun.SUMMARY)),
                sb = (ObjectNode) Json.readTree(b.resolve(EvolutionRun.SUMMARY));
        for (ObjectNode s : List.of(sa, sb)) {
            s.remove(List.of("wallSeconds", "threads"));
        }
        assertThat(sb).isEqualTo(sa);
    }

    private static List<String> lines(Path p) throws Exception {
        return Files.readAllLines(p);
    }

    /** generations.csv without its last two columns, seconds and elapsed_seconds. */
    private static List<String> withoutTimes(List<String> lines) {
        assertThat(lines.get(0)).endsWith(",seconds,elapsed_seconds");
        List<String> out = new ArrayList<>();
        for (String l : lines) {
            String[] f = l.split(",", -1);
            out.add(String.join(",", java.util.Arrays.copyOf(f, f.length - 2)));
        }
        return out;
    }

    private static ObjectNode checkpointWithoutTimes(Path dir) {
        ObjectNode c = (ObjectNode) Json.readTree(dir.resolve(EvolutionRun.CHECKPOINT));
        c.remove(List.of("elapsedSeconds", "checksum")); // the checksum covers the times
        for (JsonNode h : c.get("history")) {
            ((ObjectNode) h).remove(List.of("seconds", "elapsedSeconds"));
        }
        return c;
    }
}
