package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code evojoint sweep} and {@code evojoint merge} on the command line: the tiny sample, shards, and refusals. */
class CliSweepTest {

    private static final Path TINY = CliRun.sample("sweeps/tiny.json");

    private static String sweep(String vary, String extra) {
        return "{\"format\": \"evojoint-sweep\", \"version\": 1, \"base\": {\"constraint\": {\"type\": \"cone\","
                + " \"radiusDeg\": 20}}, \"vary\": " + vary + extra + "}";
    }

    @Test
    void theTinySampleRunsShardsMergeAndAReRunSkipsCompleteCells(@TempDir Path dir) throws Exception {
        CliRun all = CliRun.of("sweep", TINY, "--out", dir.resolve("all"), "-t", "1", "-q");
        assertThat(all.exitCode()).as(all.err()).isZero();
        assertThat(all.out()).isEqualTo("sweep tiny: 4 cells, 0 complete before, 4 completed now; index in "
                + dir.resolve("all").resolve("cells.csv") + System.lineSeparator());
        assertThat(Files.readAllLines(dir.resolve("all/cells.csv"))).hasSize(5)
                .allMatch(l -> l.endsWith(",complete") || l.startsWith("id,"));
        for (int i = 1; i <= 2; i++) {
            CliRun shard = CliRun.of("sweep", TINY, "--out", dir.resolve("s" + i), "--shard", i + "/2", "-t", "2");
            assertThat(shard.exitCode()).as(shard.err()).isZero();
            assertThat(shard.err()).contains("cell 000" + (i - 1) + " (1/2): constraint.radiusDeg="
                    + "20, repeat " + i);
        }
        CliRun merge = CliRun.of("merge", dir.resolve("s1"), dir.resolve("s2"), "--out", dir.resolve("m"));
        assertThat(merge.exitCode()).as(merge.err()).isZero();
        for (String f : List.of("sweep.json", "cells.csv", "cells.json", "cells/0003/summary.json",
                "cells/0003/checkpoint.json", "cells/0002/generations.csv", "cells/0001/best-net.json")) {
            assertThat(Files.readAllBytes(dir.resolve("m").resolve(f))).as(f)
                    .isEqualTo(Files.readAllBytes(dir.resolve("all").resolve(f)));
        }
        CliRun again = CliRun.of("sweep", TINY, "--out", dir.resolve("all"), "-q");
        assertThat(again.out()).contains("4 cells, 4 complete before, 0 completed now");
    }

    @Test
    void breadthFirstRunsEveryCombinationsFirstRepeatBeforeAnySecond(@TempDir Path dir) throws Exception {
        CliRun r = CliRun.of("sweep", TINY, "--out", dir.resolve("b"), "-t", "1", "--breadth-first");
        assertThat(r.exitCode()).as(r.err()).isZero();
        String err = r.err();
        int first = err.indexOf("cell 0002 "), second = err.indexOf("cell 0001 ");
        assertThat(first).as(err).isPositive();
        assertThat(second).as(err).isGreaterThan(first);
        assertThat(err).contains("cell 0002 (2/4): constraint.radiusDeg=40, repeat 1");
    }

    @Test
    void badSweepsAreOneLineWithExitCode3(@TempDir Path dir) {
        Path unknown = CliRun.write(dir, "u.json", sweep("[{\"key\": \"limb.axis\", \"values\": [\"X\"]}]",
                ", \"repeat\": 2"));
        Path cell = CliRun.write(dir, "c.json", sweep("[{\"key\": \"constraint.radiusDeg\", \"values\": [20, -1]}]",
                ", \"repeats\": 1"));
        Path empty = CliRun.write(dir, "e.json", sweep("{\"key\": \"limb.axis\"}", ""));
        for (Object[] c : List.of(new Object[] {unknown, unknown + ": repeat: unknown key (allowed here:"},
                new Object[] {cell, cell + ": cell 0001 (constraint.radiusDeg=-1): constraint.radiusDeg:"},
                new Object[] {empty, empty + ": vary: must be an array, got an object"})) {
            CliRun r = CliRun.of("sweep", c[0], "--out", dir.resolve("out"));
            assertThat(r.exitCode()).as(r.err()).isEqualTo(ExitCodes.BAD_INPUT);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).startsWith("evojoint: " + c[1]);
        }
        assertThat(dir.resolve("out")).doesNotExist();
    }

    @Test
    void badShardsAreUsageErrorsAndAnotherSweepInDirIsExitCode5(@TempDir Path dir) {
        for (String bad : List.of("0/2", "3/2", "x")) {
            CliRun r = CliRun.of("sweep", TINY, "--out", dir.resolve("out"), "--shard", bad);
            assertThat(r.exitCode()).isEqualTo(ExitCodes.USAGE);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).startsWith("evojoint: a shard is I/N with 1 <= I <= N");
        }
        assertThat(CliRun.of("sweep", TINY, "--out", dir.resolve("out"), "--shard-count", "2").err())
                .startsWith("evojoint: --shard-count applies only in a SLURM array job");
        CliRun first = CliRun.of("sweep", TINY, "--out", dir.resolve("out"), "--shard", "2/4", "-q");
        assertThat(first.exitCode()).as(first.err()).isZero();
        Path other = CliRun.write(dir, "o.json", sweep("[{\"key\": \"limb.axis\", \"values\": [\"X\"]}]",
                ", \"repeats\": 1"));
        CliRun r = CliRun.of("sweep", other, "--out", dir.resolve("out"), "-q");
        assertThat(r.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
        assertThat(r.errLines()).containsExactly("evojoint: " + dir.resolve("out") + " holds a different sweep (its"
                + " sweep.json is not this sweep); pass --force to run this one there, or give another --out");
        CliRun missing = CliRun.of("merge", dir.resolve("out"), "--out", dir.resolve("m"));
        assertThat(missing.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(missing.errLines()).containsExactly("evojoint: 3 of 4 cell(s) are complete in no shard: 0000,"
                + " 0002, 0003");
    }
}
