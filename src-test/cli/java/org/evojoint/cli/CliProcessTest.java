package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Quaternion;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The command line as a real process (the test classpath, {@code org.evojoint.cli.Main}): {@code correct --in}
 * streams a large file through a small heap, and an interrupted command removes its partial output and says so
 * (issue 6, faults 4 and 6).
 */
class CliProcessTest {

    @TempDir
    static Path dir;

    static TrainedNets.Fixture fixture;
    /** Uniform random rotations (with twist): a file large enough that reading it whole needs far more than 32 MB. */
    static Path big;
    static final int ROWS = 400_000;

    @BeforeAll
    static void write() throws IOException {
        fixture = TrainedNets.write(dir, TargetKind.CORRECTION);
        SplittableRandom rnd = new SplittableRandom(11);
        StringBuilder sb = new StringBuilder(ROWS * 90).append("frame,w,x,y,z\n");
        for (int i = 0; i < ROWS; i++) {
            Quaternion q = rotation(rnd);
            sb.append(i).append(',').append(q.w()).append(',').append(q.x()).append(',').append(q.y()).append(',')
                    .append(q.z()).append('\n');
        }
        big = Files.writeString(dir.resolve("big.csv"), sb);
    }

    /** A uniform random rotation (Shoemake). */
    private static Quaternion rotation(SplittableRandom rnd) {
        double u1 = rnd.nextDouble(), a = 2 * Math.PI * rnd.nextDouble(), b = 2 * Math.PI * rnd.nextDouble();
        double r1 = Math.sqrt(1 - u1), r2 = Math.sqrt(u1);
        return new Quaternion(r2 * Math.cos(b), r1 * Math.sin(a), r1 * Math.cos(a), r2 * Math.sin(b));
    }

    private static ProcessBuilder evojoint(String heap, Object... args) {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx" + heap, "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        for (Object a : args) {
            cmd.add(a.toString());
        }
        return new ProcessBuilder(cmd).directory(dir.toFile());
    }

    private static List<Path> temporaries() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().endsWith(".tmp")).toList();
        }
    }

    @Test
    void aLargeFileIsCorrectedInASmallHeap() throws Exception {
        Path out = dir.resolve("big-out.csv");
        Path err = dir.resolve("big-err.txt");
        long size = Files.size(big);

        Process p = evojoint("32m", "correct", fixture.net(), "--in", big, "--out", out)
                .redirectError(err.toFile()).redirectOutput(dir.resolve("big-stdout.txt").toFile()).start();

        assertThat(p.waitFor(300, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as(Files.readString(err)).isZero();
        assertThat(size).as("input bytes").isGreaterThan(32L << 20);
        try (Stream<String> lines = Files.lines(out)) {
            assertThat(lines.count()).isEqualTo(ROWS + 1);
        }
        // fed raw, a net trained on swings is given twisted rotations: the warning counts them
        assertThat(Files.readString(err)).doesNotContain("Exception").doesNotContain("OutOfMemory");
    }

    @Test
    void anInterruptedCorrectionRemovesItsPartialOutputAndSaysSo() throws Exception {
        interrupted("correct", fixture.net(), "--in", big, "--out", dir.resolve("cut.csv"));
    }

    @Test
    void anInterruptedDatasetRemovesItsPartialOutputAndSaysSo() throws Exception {
        String config = Files.readString(CliRun.sample(CliRun.REGULAR))
                .replace("\"train\": 1000,", "\"train\": 1000000,");
        Path c = Files.writeString(dir.resolve("large-dataset.json"), config);
        interrupted("dataset", c, "--out", dir.resolve("cut-dataset.csv"));
    }

    /** Starts the command, stops it (SIGTERM, which runs the shutdown hooks as Ctrl-C does) once it is writing. */
    private static void interrupted(Object... args) throws Exception {
        Path out = Path.of(args[args.length - 1].toString());
        Path err = dir.resolve(out.getFileName() + ".err");
        Process p = evojoint("512m", args).redirectError(err.toFile())
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (temporaries().isEmpty() && p.isAlive() && System.nanoTime() < deadline) {
            Thread.sleep(5);
        }
        List<Path> seen = temporaries();
        assertThat(seen).as("a temporary output while the command writes (%s)", Files.readString(err)).isNotEmpty();

        p.destroy();

        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).isNotZero();
        assertThat(temporaries()).isEmpty();
        assertThat(out).doesNotExist();
        assertThat(Files.readString(err, StandardCharsets.UTF_8))
                .contains("evojoint: stopped before an output was complete; removed the partial file " + seen.get(0));
    }
}
