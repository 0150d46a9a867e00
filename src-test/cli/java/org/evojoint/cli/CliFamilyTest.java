package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import org.evojoint.config.ConfigReader;
import org.evojoint.io.Json;

/** {@code evojoint family}, and a tiny sweep over a tiny family run end to end. */
class CliFamilyTest {

    private static final String TINY_FAMILY = "{\"polygons\": 2, \"vertices\": [5, 6], \"cones\": 1, \"seed\": 3}";

    @Test
    void theDefaultFamilyIsWrittenAsJsonWhosePartsAreConfigurationSections(@TempDir Path dir) throws Exception {
        Path out = dir.resolve("family.json");
        CliRun r = CliRun.of("family", "--default", "--out", out);
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("family of 25 joints, seed 1: 10 convex and 10 concave polygons, 5 cones")
                .contains("wrote " + out);
        JsonNode f = Json.readTree(out);
        assertThat(f.get("format").asText()).isEqualTo("evojoint-family");
        assertThat(f.get("spec").get("polygons").asInt()).isEqualTo(20);
        JsonNode joints = f.get("joints");
        assertThat(joints).hasSize(25);
        List<String> names = new ArrayList<>();
        for (JsonNode j : joints) {
            names.add(j.get("name").asText());
            assertThat(r.out()).contains("  " + j.get("name").asText() + " ");
            // the limb and constraint are a configuration's sections, as they are
            var tree = Json.mapper().createObjectNode();
            tree.set("limb", j.get("limb"));
            tree.set("constraint", j.get("constraint"));
            assertThat(ConfigReader.fromJson(tree).constraint().shape().label())
                    .isEqualTo(j.get("shape").asText().equals("cone") ? "cone" : "polygon");
        }
        assertThat(names).allMatch(n -> n.matches("p\\d\\d-(convex|concave)-\\d+v-(X|Y|Z|oblique)(-off)?")
                || n.matches("c\\d\\d-cone-\\d+(\\.\\d)?-(X|Y|Z|oblique)(-off)?"));
        assertThat(names.subList(20, 25)).allMatch(n -> n.startsWith("c"));
        // refused without --force; --seed draws another family
        CliRun again = CliRun.of("family", "--default", "--out", out);
        assertThat(again.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
        assertThat(again.err()).isEqualTo("evojoint: " + out + " already exists; pass --force to replace it"
                + System.lineSeparator());
        CliRun other = CliRun.of("family", "--default", "--seed", "2", "--out", out, "--force");
        assertThat(other.exitCode()).as(other.err()).isZero();
        assertThat(Json.readTree(out).get("joints").get(0)).isNotEqualTo(joints.get(0));
        // a spec file with the default's keys spelled out is the default family
        Path fromFile = dir.resolve("from-file.json");
        CliRun sample = CliRun.of("family", CliRun.sample("families/default.json"), "--out", fromFile);
        assertThat(sample.exitCode()).as(sample.err()).isZero();
        assertThat(Json.readTree(fromFile).get("joints")).isEqualTo(joints);
    }

    @Test
    void badSpecsAreOneLineWithExitCode3AndBadCommandLinesExitCode2(@TempDir Path dir) {
        List<String[]> cases = List.of(
                new String[] {"{\"vertices\": [2, 8]}", "vertices: must be [min, max] with 3 <= min <= max <= 64"},
                new String[] {"{\"boundaryDeg\": [0, 90]}", "boundaryDeg: must be [min, max] degrees with 0 < min"},
                new String[] {"{\"boundaryDeg\": [30, 180]}", "boundaryDeg: must be [min, max] degrees with 0 < min"},
                new String[] {"{\"vertices\": [5, 40]}", "minGapDeg: 40 vertices at least 10.0 degrees apart do not"
                    + " fit around a centre"},
                new String[] {"{\"cones\": 0, \"vertices\": [5, 5], \"boundaryDeg\": [20, 20.01]}",
                    "polygon 1: no "},
                new String[] {"{\"polygon\": 3}", "polygon: unknown key (allowed here: seed, polygons, vertices,"},
                new String[] {"{\"vertices\": [5]}", "vertices: must be [min, max], two integers, got 1 elements"});
        int i = 0;
        for (String[] c : cases) {
            Path spec = CliRun.write(dir, "spec" + i++ + ".json", c[0]);
            CliRun r = CliRun.of("family", spec, "--out", dir.resolve("out.json"));
            assertThat(r.exitCode()).as(c[0] + ": " + r.err()).isEqualTo(ExitCodes.BAD_INPUT);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).startsWith("evojoint: " + spec + ": " + c[1]);
        }
        assertThat(dir.resolve("out.json")).doesNotExist();
        CliRun neither = CliRun.of("family", "--out", dir.resolve("out.json"));
        assertThat(neither.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(neither.err()).startsWith("evojoint: give a family spec SPEC.json or --default");
        CliRun both = CliRun.of("family", CliRun.sample("families/default.json"), "--default", "--out",
                dir.resolve("out.json"));
        assertThat(both.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(both.err()).contains("not both");
    }

    @Test
    void aTinySweepOverATinyFamilyRunsEndToEndLabelledByTheJoints(@TempDir Path dir) throws Exception {
        Path sweep = CliRun.write(dir, "sweep.json", "{\"format\": \"evojoint-sweep\", \"version\": 1, \"name\":"
                + " \"tiny-family\", \"base\": {\"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30},"
                + " \"evolution\": {\"population\": 4, \"generations\": 2, \"maxHidden\": 3}, \"training\":"
                + " {\"maxEpochs\": 10}}, \"vary\": [{\"family\": " + TINY_FAMILY + "}], \"repeats\": 1}");
        Path spec = CliRun.write(dir, "spec.json", TINY_FAMILY);
        CliRun family = CliRun.of("family", spec, "--out", dir.resolve("family.json"));
        assertThat(family.exitCode()).as(family.err()).isZero();
        List<String> names = new ArrayList<>();
        Json.readTree(dir.resolve("family.json")).get("joints").forEach(j -> names.add(j.get("name").asText()));
        assertThat(names).hasSize(3);

        Path out = dir.resolve("out");
        CliRun r = CliRun.of("sweep", sweep, "--out", out, "-t", "1");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("sweep tiny-family: 3 cells, 0 complete before, 3 completed now");
        for (int i = 0; i < 3; i++) {
            assertThat(r.err()).contains("cell 000" + i + " (" + (i + 1) + "/3): joint=" + names.get(i)
                    + ", repeat 1");
        }
        List<String> csv = Files.readAllLines(out.resolve("cells.csv"));
        assertThat(csv.get(0)).isEqualTo("id,index,combination,repeat,joint,limb,constraint,datasetSeed,"
                + "evolutionSeed,dir,status");
        for (int i = 0; i < 3; i++) {
            assertThat(csv.get(i + 1)).startsWith("000" + i + "," + i + "," + i + ",1," + names.get(i) + ",")
                    .endsWith(",complete");
        }
        JsonNode index = Json.readTree(out.resolve("cells.json"));
        assertThat(index.get("labels").toString()).isEqualTo("[\"joint\"]");
        assertThat(index.get("cells").get(2).get("labels").get("joint").asText()).isEqualTo(names.get(2));
        assertThat(index.get("cells").get(2).get("values").get("constraint").get("type").asText()).isEqualTo("cone");
        JsonNode recorded = Json.readTree(out.resolve("sweep.json")).get("vary").get(0);
        assertThat(recorded.get("labels").toString()).isEqualTo(Json.mapper().valueToTree(names).toString());
        assertThat(recorded.get("values")).hasSize(3);
        // every cell is a normal run directory of its joint's configuration
        JsonNode config = Json.readTree(out.resolve("cells/0001/config.json"));
        assertThat(config.get("constraint")).isEqualTo(Json.readTree(dir.resolve("family.json")).get("joints").get(1)
                .get("constraint"));
        assertThat(out.resolve("cells/0002/best-net.json")).exists();
        CliRun again = CliRun.of("sweep", sweep, "--out", out, "-q");
        assertThat(again.out()).contains("3 cells, 3 complete before, 0 completed now");
        // sharded and merged, the labelled index is the unsharded one, byte for byte
        for (int i = 1; i <= 2; i++) {
            CliRun shard = CliRun.of("sweep", sweep, "--out", dir.resolve("s" + i), "--shard", i + "/2", "-q");
            assertThat(shard.exitCode()).as(shard.err()).isZero();
        }
        CliRun merge = CliRun.of("merge", dir.resolve("s1"), dir.resolve("s2"), "--out", dir.resolve("m"));
        assertThat(merge.exitCode()).as(merge.err()).isZero();
        for (String f : List.of("sweep.json", "cells.csv", "cells.json", "cells/0001/summary.json")) {
            assertThat(Files.readAllBytes(dir.resolve("m").resolve(f))).as(f)
                    .isEqualTo(Files.readAllBytes(out.resolve(f)));
        }
    }
}
