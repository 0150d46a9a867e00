package org.evojoint.sweep;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.evojoint.config.ConfigException;
import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.io.InvalidValueException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.testing.Samples;

/** Reading sweep files and expanding them into cells: order, seeds, configurations, and every refusal. */
class SweepCellsTest {

    private static String sweep(String vary, String extra) {
        return "{\"format\": \"evojoint-sweep\", \"version\": 1, \"base\": {\"constraint\": {\"type\": \"cone\","
                + " \"radiusDeg\": 20}}, \"vary\": " + vary + extra + "}";
    }

    @Test
    void cellsAreTheProductOfTheValuesLastKeyFastestRepeatsInnermost() {
        Sweep s = Sweep.of(SweepReader.parse(sweep("[{\"key\": \"constraint.radiusDeg\", \"values\": [10, 30]},"
                + " {\"key\": \"limb.axis\", \"values\": [\"X\", \"Y\", \"Z\"]}]", ", \"repeats\": 2, \"seed\": 9"),
                null));
        List<SweepCell> cells = s.cells();
        assertThat(cells).hasSize(12);
        SweepCell c = cells.get(7); // combination 3 = radius 30, axis X; repeat 2
        assertThat(c.id()).isEqualTo("0007");
        assertThat(c.combination()).isEqualTo(3);
        assertThat(c.repeat()).isEqualTo(2);
        assertThat(s.describe(c)).isEqualTo("constraint.radiusDeg=30, limb.axis=\"X\"");
        assertThat(c.config().limbAxis()).isEqualTo(Vec3.X);
        assertThat(((ConstraintConfig.Cone) c.config().constraint()).radiusDeg()).isEqualTo(30);
        // the cone's centre defaults to the limb axis, as in a configuration file
        assertThat(((ConstraintConfig.Cone) c.config().constraint()).center()).isEqualTo(Vec3.X);
        assertThat(c.datasetSeed()).isEqualTo(Rng.stream(9, 1, 2).nextLong() >>> 1);
        assertThat(c.evolutionSeed()).isEqualTo(Rng.stream(9, 2, 3, 2).nextLong() >>> 1);
        assertThat(c.config().dataset().seed()).isEqualTo(c.datasetSeed());
        assertThat(c.config().evolution().seed()).isEqualTo(c.evolutionSeed());
        // one dataset seed per repeat, the same for every combination; evolution seeds all different
        assertThat(cells.get(1).datasetSeed()).isEqualTo(c.datasetSeed()).isNotEqualTo(cells.get(0).datasetSeed());
        assertThat(cells.stream().map(SweepCell::evolutionSeed).distinct()).hasSize(12);
    }

    @Test
    void repeatsDefaultToFiveAndVariedSeedsWin() {
        Sweep s = Sweep.of(SweepReader.parse(sweep("[{\"key\": \"evolution.seed\", \"values\": [4, 5]}]", ""), null));
        assertThat(s.cells()).hasSize(10);
        assertThat(s.cells().get(6).config().evolution().seed()).isEqualTo(5);
    }

    @Test
    void wholeObjectsAreValuesAndTheBaseMayBeAFile(@TempDir Path dir) throws Exception {
        Files.writeString(dir.resolve("base.json"), "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}}");
        Sweep s = Sweep.of(SweepReader.parse("{\"format\": \"evojoint-sweep\", \"version\": 1, \"base\":"
                + " \"base.json\", \"repeats\": 1, \"vary\": [{\"key\": \"constraint\", \"values\": [{\"type\":"
                + " \"cone\", \"radiusDeg\": 50}, {\"type\": \"polygon\", \"center\": \"Y\", \"vertices\": [[0.3, 1,"
                + " 0.3], [-0.3, 1, 0.3], [-0.3, 1, -0.3], [0.3, 1, -0.3]]}]}]}", dir));
        assertThat(s.cells().get(1).config().constraint()).isInstanceOf(ConstraintConfig.Polygon.class);
        // sweep.json inlines the base, and reads back to the same sweep
        assertThat(s.json()).contains("\"radiusDeg\" : 20").doesNotContain("base.json");
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());
    }

    @Test
    void withoutVaryTheBaseIsRepeatedWithItsOwnSeeds() {
        String noVary = "{\"format\": \"evojoint-sweep\", \"version\": 1, \"repeats\": 3, \"seed\": 7,"
                + " \"base\": {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 35}}}";
        Sweep s = Sweep.of(SweepReader.parse(noVary, null));
        Sweep empty = Sweep.of(SweepReader.parse(sweep("[]", ", \"repeats\": 3, \"seed\": 7")
                .replace("\"radiusDeg\": 20", "\"radiusDeg\": 35"), null));
        assertThat(s.spec().combinations()).isEqualTo(1);
        assertThat(s.cells()).extracting(SweepCell::repeat).containsExactly(1, 2, 3);
        assertThat(s.cells()).extracting(SweepCell::combination).containsOnly(0);
        assertThat(s.cells()).extracting(c -> ((ConstraintConfig.Cone) c.config().constraint()).radiusDeg())
                .containsOnly(35.0);
        assertThat(s.cells()).extracting(SweepCell::evolutionSeed).doesNotHaveDuplicates();
        assertThat(s.cells()).extracting(SweepCell::datasetSeed).doesNotHaveDuplicates();
        assertThat(s.describe(s.cells().get(0))).isEmpty();
        // "vary": [] is the same sweep as no vary at all, and sweep.json reads back to it
        assertThat(empty.cells()).extracting(SweepCell::evolutionSeed)
                .isEqualTo(s.cells().stream().map(SweepCell::evolutionSeed).toList());
        assertThat(Sweep.of(SweepReader.parse(s.json(), null)).json()).isEqualTo(s.json());
    }

    @Test
    void badSweepsAreRefusedNamingTheKey() {
        assertThatThrownBy(() -> SweepReader.parse(sweep("{}", ""), null)).isInstanceOf(InvalidValueException.class)
                .hasMessageStartingWith("vary: must be an array");
        assertThatThrownBy(() -> SweepReader.parse(sweep("[{\"key\": \"a\", \"values\": [1]}]", ", \"extra\": 1"),
                null)).hasMessageStartingWith("extra: unknown key (allowed here: format, version");
        assertThatThrownBy(() -> SweepReader.parse(sweep("[{\"key\": \"constraint..radiusDeg\", \"values\": [1]}]",
                ""), null)).hasMessageStartingWith("vary[0].key: must be a dotted configuration key");
        assertThatThrownBy(() -> SweepReader.parse(sweep("[{\"key\": \"limb.axis\", \"values\": []}]", ""), null))
                .hasMessage("vary[0].values: must list at least one value");
        assertThatThrownBy(() -> SweepReader.parse(sweep("[{\"key\": \"limb.axis\", \"values\": [\"X\"]}]",
                ", \"repeats\": 0"), null)).hasMessage("repeats: must be at least 1, got 0");
        assertThatThrownBy(() -> SweepReader.parse(sweep("[{\"key\": \"constraint\", \"values\": [1]},"
                + " {\"key\": \"constraint.radiusDeg\", \"values\": [1]}]", ""), null))
                .hasMessageStartingWith("vary[1].key: \"constraint.radiusDeg\" overlaps vary[0]'s \"constraint\"");
        assertThatThrownBy(() -> SweepReader.parse("{\"format\": \"evojoint-run\", \"version\": 1}", null))
                .hasMessage("format: must be \"evojoint-sweep\", got \"evojoint-run\"");
    }

    @Test
    void aBadCellNamesTheCellItsValuesAndTheKey() {
        SweepSpec spec = SweepReader.parse(sweep("[{\"key\": \"constraint.radiusDeg\", \"values\": [20, 500]}]",
                ", \"repeats\": 1"), null);
        assertThatThrownBy(() -> Sweep.of(spec)).isInstanceOf(InvalidValueException.class)
                .hasMessageStartingWith("cell 0001 (constraint.radiusDeg=500): constraint.radiusDeg: ");
        SweepSpec typo = SweepReader.parse(sweep("[{\"key\": \"evolution.popluation\", \"values\": [4]}]",
                ", \"repeats\": 1"), null);
        assertThatThrownBy(() -> Sweep.of(typo)).hasMessageStartingWith(
                "cell 0000 (evolution.popluation=4): evolution.popluation: unknown key (allowed here:");
        SweepSpec through = SweepReader.parse(sweep("[{\"key\": \"constraint.radiusDeg.x\", \"values\": [4]}]",
                ", \"repeats\": 1"), null);
        assertThatThrownBy(() -> Sweep.of(through)).hasMessageStartingWith("vary[0].key: \"constraint.radiusDeg.x\""
                + " goes through constraint.radiusDeg, which is not an object");
        assertThat(ConfigException.class).isAssignableTo(InvalidValueException.class);
    }

    @Test
    void shardsDealCellsInTurnAndSlurmTasksCountFromTheFirst() {
        Shard s = Shard.parse("2/3");
        assertThat(List.of(0, 1, 2, 3, 4).stream().filter(s::contains)).containsExactly(1, 4);
        for (String bad : List.of("0/3", "4/3", "1/0", "a/b", "2", "-1/2", "1/2/3")) {
            assertThatThrownBy(() -> Shard.parse(bad)).isInstanceOf(SweepException.class)
                    .hasMessageContaining("1 <= I <= N");
        }
        assertThat(Shard.fromSlurm(Map.of(), null)).isNull();
        assertThat(Shard.fromSlurm(Map.of("SLURM_ARRAY_TASK_ID", "0", "SLURM_ARRAY_TASK_MIN", "0",
                "SLURM_ARRAY_TASK_COUNT", "4"), null)).isEqualTo(new Shard(1, 4));
        assertThat(Shard.fromSlurm(Map.of("SLURM_ARRAY_TASK_ID", "4", "SLURM_ARRAY_TASK_MIN", "1"), 4))
                .isEqualTo(new Shard(4, 4));
        assertThatThrownBy(() -> Shard.fromSlurm(Map.of("SLURM_ARRAY_TASK_ID", "3"), null))
                .hasMessageContaining("--shard-count");
        assertThatThrownBy(() -> Shard.fromSlurm(Map.of("SLURM_ARRAY_TASK_ID", "5", "SLURM_ARRAY_TASK_MIN", "1"), 4))
                .hasMessage("SLURM array task 5 (first task 1) is not one of 4 shards");
    }

    @Test
    void theSampleSweepsExpand() {
        Sweep radius = Sweep.of(SweepReader.read(Samples.dir().resolve("sweeps/radius.json")));
        assertThat(radius.cells()).hasSize(10 * 2 * 5);
        SweepCell last = radius.cells().get(99); // radius outermost, hemisphere next, repeats innermost
        assertThat(((ConstraintConfig.Cone) last.config().constraint()).radiusDeg()).isEqualTo(170);
        assertThat(last.config().dataset().hemisphere()).isEqualTo(HemisphereMode.CANONICAL);
        assertThat(radius.cells().get(94).config().dataset().hemisphere()).isEqualTo(HemisphereMode.AS_SAMPLED);
        assertThat(radius.cells().get(95).config().dataset().hemisphere()).isEqualTo(HemisphereMode.CANONICAL);
        assertThat(last.config().dataset().sampler()).isInstanceOf(SamplerSpec.Paper.class);
        assertThat(last.config().dataset().train()).isEqualTo(1000);
        // the faithful profile's stopping rule and input, as in samples/paper/
        RunConfig paper = ConfigReader.read(Samples.dir().resolve("paper/table3-regular.json"));
        assertThat(last.config().training()).isEqualTo(paper.training());
        assertThat(last.config().dataset().inputMode()).isEqualTo(paper.dataset().inputMode());
        Sweep alignment = Sweep.of(SweepReader.read(Samples.dir().resolve("sweeps/alignment.json")));
        assertThat(alignment.cells()).hasSize(15);
        SweepCell x = alignment.cells().get(10);
        assertThat(x.config().limbAxis()).isEqualTo(Vec3.X);
        assertThat(((ConstraintConfig.Cone) x.config().constraint()).center()).isEqualTo(Vec3.X);
        assertThat(x.config().training()).isEqualTo(paper.training());
        assertThat(Sweep.of(SweepReader.read(Samples.dir().resolve("sweeps/tiny.json"))).cells()).hasSize(4);
        for (String row : List.of("regular", "irregular")) {
            Sweep t = Sweep.of(SweepReader.read(Samples.dir().resolve("sweeps/table3-" + row + ".json")));
            RunConfig base = ConfigReader.read(Samples.dir().resolve("paper/table3-" + row + ".json"));
            assertThat(t.cells()).hasSize(5);
            assertThat(t.cells()).extracting(c -> c.config().constraint()).containsOnly(base.constraint());
            assertThat(t.cells()).extracting(c -> c.config().training()).containsOnly(base.training());
        }
    }
}
