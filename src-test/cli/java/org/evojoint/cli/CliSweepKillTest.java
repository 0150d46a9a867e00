package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A sweep killed with SIGKILL in the middle of a cell (a real process, {@code org.evojoint.cli.Main}) and run
 * again ends with the same files, byte for byte, as a sweep never interrupted.
 */
class CliSweepKillTest {

    private static final String SWEEP = """
            {"format": "evojoint-sweep", "version": 1, "name": "kill",
             "base": {"constraint": {"type": "cone", "radiusDeg": 20},
                      "dataset": {"train": 60, "validation": 30, "test": 30},
                      "evolution": {"population": 6, "generations": 8, "maxHidden": 4},
                      "training": {"maxEpochs": 20}},
             "vary": [{"key": "constraint.radiusDeg", "values": [20, 60]}],
             "repeats": 2, "seed": 7}
            """;

    @Test
    void aKilledSweepRunAgainGivesTheUninterruptedFiles(@TempDir Path dir) throws Exception {
        Path sweep = CliRun.write(dir, "kill.json", SWEEP);
        Path killed = dir.resolve("killed");
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), Main.class.getName(), "sweep", sweep.toString(),
                "--out", killed.toString(), "-t", "1", "-q"));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true)
                .redirectOutput(dir.resolve("killed-out.txt").toFile()).start();
        Path cue = killed.resolve("cells/0001/checkpoint.json");
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (!Files.exists(cue) && p.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        p.destroyForcibly(); // SIGKILL: no shutdown hooks, nothing tidied
        assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        assertThat(Files.exists(cue)).as(Files.readString(dir.resolve("killed-out.txt"))).isTrue();
        assertThat(killed.resolve("cells/0003/summary.json")).doesNotExist(); // killed mid-sweep

        CliRun again = CliRun.of("sweep", sweep, "--out", killed, "-t", "2", "-q");
        assertThat(again.exitCode()).as(again.err()).isZero();
        assertThat(again.out()).contains("4 cells, 1 complete before, 3 completed now");
        CliRun whole = CliRun.of("sweep", sweep, "--out", dir.resolve("whole"), "-t", "1", "-q");
        assertThat(whole.exitCode()).as(whole.err()).isZero();
        Map<String, String> expected = content(dir.resolve("whole"));
        assertThat(expected).containsKey("cells/0003/summary.json").containsKey("cells.json");
        assertThat(content(killed)).isEqualTo(expected);
    }

    /** Every file outside local/, by relative path (temporary files a kill leaves would show here). */
    private static Map<String, String> content(Path dir) {
        Map<String, String> out = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path f : (Iterable<Path>) s::iterator) {
                String rel = dir.relativize(f).toString();
                if (Files.isRegularFile(f) && !rel.startsWith("local/")) {
                    out.put(rel, Files.readString(f, java.nio.charset.StandardCharsets.ISO_8859_1));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out;
    }
}
