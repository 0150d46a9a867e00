package org.evojoint.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Generation;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.io.Json;

/**
 * Running sweeps in directories: a tiny sweep end to end, shards merged into exactly the unsharded directory,
 * resuming after a stop to exactly the uninterrupted directory, and the refusals (another sweep, a shard in use,
 * merges of unfit shard sets).
 */
class SweepRunTest {

    private static SweepRun.Outcome run(Sweep s, Path dir, Shard shard, int threads) throws InterruptedException {
        return SweepRun.run(s, dir, shard, threads, false, SweepListener.NONE, new RunControl());
    }

    @Test
    void aTinySweepWritesEveryCellAsARunDirectoryAndAnIndex(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        SweepRun.Outcome o = run(s, dir, Shard.ALL, 2);
        assertThat(o).isEqualTo(new SweepRun.Outcome(4, 0, 4, false));
        assertThat(Files.readString(dir.resolve(SweepRun.SWEEP_FILE))).isEqualTo(s.json());
        List<String> rows = Files.readAllLines(dir.resolve(SweepIndex.CSV));
        assertThat(rows.get(0)).isEqualTo("id,index,combination,repeat,constraint.radiusDeg,datasetSeed,"
                + "evolutionSeed,dir,status");
        SweepCell c = s.cells().get(2);
        assertThat(rows.get(3)).isEqualTo("0002,2,1,1,40," + c.datasetSeed() + "," + c.evolutionSeed()
                + ",cells/0002,complete");
        JsonNode summary = Json.readTree(dir.resolve("cells/0002").resolve(EvolutionRun.SUMMARY));
        assertThat(summary.get("evolutionSeed").asLong()).isEqualTo(c.evolutionSeed());
        assertThat(summary.get("datasetSeed").asLong()).isEqualTo(c.datasetSeed());
        assertThat(summary.get("generations").asInt()).isEqualTo(3);
        assertThat(summary.get("wallSeconds").asDouble()).isZero(); // the time is in local/timings
        assertThat(summary.get("threads").asInt()).isZero(); // not recorded: the files ignore the thread count
        assertThat(dir.resolve("cells/0002").resolve(EvolutionRun.LOCK)).isEmptyFile(); // no process id left
        assertThat(Json.readTree(dir.resolve(SweepRun.TIMINGS).resolve("0002.json")).get("threads").asInt())
                .isEqualTo(2);
        JsonNode index = Json.readTree(dir.resolve(SweepIndex.JSON));
        assertThat(index.get("cells").get(2).get("values").get("constraint.radiusDeg").asInt()).isEqualTo(40);
        assertThat(index.get("cells").get(2).get("summary").asText()).isEqualTo("cells/0002/summary.json");
        // running again finds everything complete and changes nothing
        Map<String, String> before = TinySweeps.content(dir);
        assertThat(run(s, dir, Shard.ALL, 1)).isEqualTo(new SweepRun.Outcome(4, 4, 0, false));
        assertThat(TinySweeps.content(dir)).isEqualTo(before);
    }

    @Test
    void shardsMergedAreTheUnshardedSweepByteForByteWhateverTheThreads(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        run(s, dir.resolve("all"), Shard.ALL, 1);
        List<Path> shards = List.of(dir.resolve("s1"), dir.resolve("s2"), dir.resolve("s3"));
        for (int i = 0; i < 3; i++) {
            assertThat(run(s, shards.get(i), new Shard(i + 1, 3), 2).completed()).isEqualTo(i == 0 ? 2 : 1);
        }
        assertThat(Files.readString(shards.get(1).resolve(SweepIndex.CSV))).contains("cells/0000,pending")
                .contains("cells/0001,complete");
        SweepMerge.merge(shards, dir.resolve("merged"));
        Map<String, String> all = TinySweeps.content(dir.resolve("all"));
        assertThat(all).containsKey("cells/0003/summary.json");
        assertThat(TinySweeps.content(dir.resolve("merged"))).isEqualTo(all);
        assertThat(Files.readString(dir.resolve("merged").resolve(SweepRun.TIMINGS).resolve("0001.json")))
                .isEqualTo(Files.readString(shards.get(1).resolve(SweepRun.TIMINGS).resolve("0001.json")));
        // shards sharing one directory give the same directory too
        for (int i = 3; i >= 1; i--) {
            run(s, dir.resolve("shared"), new Shard(i, 3), 1);
        }
        assertThat(TinySweeps.content(dir.resolve("shared"))).isEqualTo(all);
    }

    @Test
    void shardsRunningAtOnceInOneDirectoryGiveTheUnshardedSweep(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        run(s, dir.resolve("all"), Shard.ALL, 1);
        Path shared = dir.resolve("shared");
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(2);
        try {
            List<java.util.concurrent.Future<SweepRun.Outcome>> runs = List.of(
                    pool.submit(() -> run(s, shared, new Shard(1, 2), 1)),
                    pool.submit(() -> run(s, shared, new Shard(2, 2), 1)));
            for (java.util.concurrent.Future<SweepRun.Outcome> f : runs) {
                assertThat(f.get().completed()).isEqualTo(2);
            }
        } finally {
            pool.shutdownNow();
        }
        assertThat(TinySweeps.content(shared)).isEqualTo(TinySweeps.content(dir.resolve("all")));
    }

    @Test
    void breadthFirstRunsRepeatByRepeatAndGivesTheSameDirectory(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        run(s, dir.resolve("all"), Shard.ALL, 1);
        List<String> started = new java.util.ArrayList<>();
        SweepListener order = new SweepListener() {
            @Override
            public void cellStarted(SweepCell c, int from) {
                started.add(c.id() + " repeat " + c.repeat());
            }
        };
        SweepRun.Outcome o = SweepRun.run(s, dir.resolve("breadth"), Shard.ALL, 2, false, true, order,
                new RunControl());
        assertThat(o).isEqualTo(new SweepRun.Outcome(4, 0, 4, false));
        assertThat(started).containsExactly("0000 repeat 1", "0002 repeat 1", "0001 repeat 2", "0003 repeat 2");
        assertThat(TinySweeps.content(dir.resolve("breadth"))).isEqualTo(TinySweeps.content(dir.resolve("all")));
        // within a shard too: shard 2 of 2 holds cells 1 and 3, both repeat 2, in index order
        started.clear();
        SweepRun.run(s, dir.resolve("shard"), new Shard(2, 2), 1, false, true, order, new RunControl());
        assertThat(started).containsExactly("0001 repeat 2", "0003 repeat 2");
    }

    @Test
    void aStoppedSweepResumesToTheUninterruptedBytes(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        run(s, dir.resolve("all"), Shard.ALL, 1);
        RunControl control = new RunControl();
        SweepListener stopInCell2 = new SweepListener() {
            private String cell;

            @Override
            public void cellStarted(SweepCell c, int from) {
                cell = c.id();
            }

            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                if (cell.equals("0002") && g.stats().generation() == 1) {
                    control.stop();
                }
            }
        };
        Path d = dir.resolve("stopped");
        Files.createDirectories(d);
        Files.writeString(d.resolve(".cells.csv.k3j9.tmp"), "left by a kill -9 while the index was written");
        SweepRun.Outcome o = SweepRun.run(s, d, Shard.ALL, 2, false, stopInCell2, control);
        assertThat(o).isEqualTo(new SweepRun.Outcome(4, 0, 2, true));
        assertThat(Files.readString(d.resolve(SweepIndex.CSV))).contains("cells/0002,partial")
                .contains("cells/0003,pending");
        int[] from = new int[4];
        SweepRun.run(s, d, Shard.ALL, 1, false, new SweepListener() {
            @Override
            public void cellStarted(SweepCell c, int fromGeneration) {
                from[c.index()] = fromGeneration + 1;
            }
        }, new RunControl());
        assertThat(from).containsExactly(0, 0, 3, 1); // cell 0002 continued from its checkpoint
        assertThat(TinySweeps.content(d)).isEqualTo(TinySweeps.content(dir.resolve("all")));
    }

    @Test
    void anotherSweepOrASecondRunOfTheShardIsRefused(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        Path d = dir.resolve("d");
        Files.createDirectories(d);
        Files.writeString(d.resolve("notes.txt"), "mine");
        assertThatThrownBy(() -> run(s, d, Shard.ALL, 1)).isInstanceOf(SweepRun.OccupiedException.class)
                .hasMessage(d + " is not empty and holds no sweep; pass --force to run the sweep there, or give"
                        + " another --out");
        Files.delete(d.resolve("notes.txt"));
        try (FileLocks.Held held = FileLocks.tryLock(d.resolve("local/shard-2-of-3.lock"))) {
            assertThat(held).isNotNull();
            assertThatThrownBy(() -> run(s, d, new Shard(2, 3), 1)).isInstanceOf(SweepRun.InUseException.class)
                    .hasMessageStartingWith(d + " is in use by another sweep of shard 2/3");
            assertThat(run(s, d, new Shard(1, 3), 1).completed()).isEqualTo(2); // another shard runs meanwhile
        }
        Sweep other = Sweep.of(SweepReader.parse(TinySweeps.TINY.replace("\"seed\": 3", "\"seed\": 4"), null));
        assertThatThrownBy(() -> run(other, d, Shard.ALL, 1)).isInstanceOf(SweepRun.OccupiedException.class)
                .hasMessageStartingWith(d + " holds a different sweep");
        SweepRun.run(other, d, new Shard(3, 3), 1, true, SweepListener.NONE, new RunControl());
        assertThat(Files.readString(d.resolve(SweepRun.SWEEP_FILE))).isEqualTo(other.json());
    }

    @Test
    void mergeRefusesDifferentSweepsOverlapsAndMissingCells(@TempDir Path dir) throws Exception {
        Sweep s = TinySweeps.tiny();
        Path a = dir.resolve("a"), b = dir.resolve("b"), c = dir.resolve("c");
        run(s, a, new Shard(1, 2), 1);
        run(s, b, new Shard(2, 2), 1);
        assertThatThrownBy(() -> SweepMerge.merge(List.of(a), dir.resolve("m1"))).isInstanceOf(SweepException.class)
                .hasMessage("2 of 4 cell(s) are complete in no shard: 0001, 0003");
        assertThatThrownBy(() -> SweepMerge.merge(List.of(a, b, a), dir.resolve("m2")))
                .hasMessage("2 cell(s) are complete in more than one shard: 0000 (in " + a + " and " + a + "), 0002"
                        + " (in " + a + " and " + a + ")");
        Sweep other = Sweep.of(SweepReader.parse(TinySweeps.TINY.replace("\"seed\": 3", "\"seed\": 4"), null));
        run(other, c, new Shard(2, 2), 1);
        assertThatThrownBy(() -> SweepMerge.merge(List.of(a, c), dir.resolve("m3")))
                .hasMessage(c + " holds a different sweep than " + a + " (their sweep.json differ)");
        assertThat(dir.resolve("m1")).doesNotExist();
        Files.createDirectories(dir.resolve("m4"));
        Files.writeString(dir.resolve("m4/x"), "");
        assertThatThrownBy(() -> SweepMerge.merge(List.of(a, b), dir.resolve("m4")))
                .isInstanceOf(SweepRun.OccupiedException.class);
    }
}
