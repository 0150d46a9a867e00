package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.Split;
import org.evojoint.io.Json;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** {@code evojoint dataset}: writes the CSV, prints the summary, respects existing files. */
class CliDatasetTest {

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {CliRun.REGULAR, CliRun.IRREGULAR})
    void writesTheCsvAndPrintsCountsAndPca(String sample) throws Exception {
        Path out = dir.resolve("d.csv");

        CliRun r = CliRun.of("dataset", CliRun.sample(sample), "--out", out);

        assertThat(r.exitCode()).as(r.err()).isEqualTo(ExitCodes.OK);
        assertThat(r.err()).isEmpty();
        List<String> lines = Files.readAllLines(out, StandardCharsets.UTF_8);
        assertThat(lines.get(0)).isEqualTo("split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid");
        assertThat(lines).hasSize(2501);
        Dataset d = DatasetCsv.read(out);
        assertThat(r.out()).containsPattern("(?m)^  train\\s+1000\\s+" + d.train().invalidCount() + "\\s+[0-9.]+%\\s+0$")
                .containsPattern("(?m)^  validation\\s+500\\s+" + d.validation().invalidCount() + "\\s")
                .containsPattern("(?m)^  test\\s+1000\\s+" + d.test().invalidCount() + "\\s")
                .containsPattern("(?m)^  all\\s+2500\\s+" + d.all().invalidCount() + "\\s")
                .contains("PCA of the inputs (2500 patterns)")
                .containsPattern("(?m)^  4\\s+\\S+\\s+[0-9.]+%\\s+\\(")
                .contains("variance of the contributions: ")
                .contains("seed 1")
                .doesNotContain("near the boundary")
                .endsWith("wrote " + out + System.lineSeparator());
    }

    @Test
    void withABoundaryShareTheSummaryCountsTheNearPatternsOfEverySplit() throws Exception {
        Path config = Files.writeString(dir.resolve("focus.json"), "{\"constraint\": {\"type\": \"cone\","
                + " \"radiusDeg\": 20}, \"dataset\": {\"train\": 400, \"validation\": 100, \"test\": 200,"
                + " \"boundaryShare\": 0.25, \"boundaryBandDeg\": 5}}");
        Path out = dir.resolve("f.csv"), outJson = dir.resolve("f-json.csv");

        CliRun text = CliRun.of("dataset", config, "--out", out);
        CliRun json = CliRun.of("dataset", config, "--out", outJson, "--json");

        assertThat(text.exitCode()).as(text.err()).isEqualTo(ExitCodes.OK);
        Dataset d = DatasetCsv.read(out);
        RunConfig rc = ConfigReader.read(config);
        BoundaryFocus f = rc.dataset().boundaryFocus().orElseThrow();
        int validation = f.countNear(rc.joint(), d.validation()), test = f.countNear(rc.joint(), d.test());
        assertThat(text.out()).contains("near the boundary (within 5 deg; dataset.boundaryShare 0.25 sets the train"
                        + " split's share, the others are as sampled):")
                .containsPattern("(?m)^  split\\s+patterns\\s+near\\s+share$")
                .containsPattern("(?m)^  train\\s+400\\s+100\\s+25.00%$")
                .containsPattern("(?m)^  validation\\s+100\\s+" + validation + "\\s")
                .containsPattern("(?m)^  test\\s+200\\s+" + test + "\\s")
                .containsPattern("(?m)^  all\\s+700\\s+" + (100 + validation + test) + "\\s")
                // the validity table is the one printed without the key
                .containsPattern("(?m)^  train\\s+400\\s+" + d.train().invalidCount() + "\\s+[0-9.]+%\\s+0$");
        assertThat(json.exitCode()).as(json.err()).isEqualTo(ExitCodes.OK);
        JsonNode j = Json.parse(json.out());
        assertThat(j.get("splits").get("train").get("nearBoundary").asInt()).isEqualTo(100);
        assertThat(j.get("splits").get("validation").get("nearBoundary").asInt()).isEqualTo(validation);
        assertThat(j.get("splits").get("test").get("nearBoundary").asInt()).isEqualTo(test);
    }

    @Test
    void existingOutputIsRefusedAndLeftUntouched() throws Exception {
        Path out = dir.resolve("d.csv");
        Files.writeString(out, "keep me\n");

        CliRun r = CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", out);

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS).isEqualTo(5);
        assertThat(Files.readString(out)).isEqualTo("keep me\n");
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).startsWith("evojoint: ").contains(out.toString(), "already exists", "--force");
        assertThat(r.out()).isEmpty();
        assertThat(Files.list(dir)).containsExactly(out);
    }

    @Test
    void forceReplacesTheOutput() throws Exception {
        Path out = dir.resolve("d.csv");
        Files.writeString(out, "old\n");

        CliRun r = CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "-o", out, "--force");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OK);
        assertThat(Files.readAllLines(out)).hasSize(2501).first().isEqualTo(DatasetCsv.HEADER);
        assertThat(Files.list(dir)).containsExactly(out);
    }

    @Test
    void seedOptionOverridesTheConfiguredSeed() throws Exception {
        Path byConfig = dir.resolve("a.csv"), seed1 = dir.resolve("b.csv"), seed2 = dir.resolve("c.csv");

        CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", byConfig);
        CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", seed1, "--seed", "1");
        CliRun r = CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", seed2, "--seed", "2");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OK);
        assertThat(r.out()).contains("seed 2");
        assertThat(Files.readAllBytes(seed1)).isEqualTo(Files.readAllBytes(byConfig));
        assertThat(Files.readAllBytes(seed2)).isNotEqualTo(Files.readAllBytes(byConfig));
        Dataset a = DatasetCsv.read(byConfig), c = DatasetCsv.read(seed2);
        assertThat(c.train().size()).isEqualTo(1000);
        assertThat(c.train().input(0)).isNotEqualTo(a.train().input(0));
    }

    @Test
    void jsonSummaryIsParseableAndCountsTheSplits() throws Exception {
        Path out = dir.resolve("d.csv");

        CliRun r = CliRun.of("dataset", CliRun.sample(CliRun.IRREGULAR), "--out", out, "--json");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OK);
        JsonNode j = Json.parse(r.out()); // strict: the whole of stdout is one JSON document
        Dataset d = DatasetCsv.read(out);
        assertThat(j.get("out").asText()).isEqualTo(out.toString());
        for (Split s : Split.values()) {
            JsonNode e = j.get("splits").get(s.label());
            assertThat(e.get("patterns").asInt()).isEqualTo(d.split(s).size());
            assertThat(e.get("invalid").asInt()).isEqualTo(d.split(s).invalidCount());
            assertThat(e.get("excluded").asInt()).isZero();
        }
        assertThat(j.get("splits").get("train").get("patterns").asInt()).isEqualTo(1000);
        assertThat(j.get("splits").get("validation").get("patterns").asInt()).isEqualTo(500);
        assertThat(j.get("excluded").asInt()).isZero();
        assertThat(j.get("pca").get("patterns").asInt()).isEqualTo(2500);
        assertThat(j.get("pca").get("components")).hasSize(4);
        assertThat(j.get("splits").get("train").has("nearBoundary")).isFalse();
    }

    /** A configuration may ask for a single pattern; the summary then has no PCA, which needs two. */
    @Test
    void singlePatternDatasetSucceedsWithoutPca() throws Exception {
        Path config = Files.writeString(dir.resolve("one.json"), "{\"constraint\": {\"type\": \"cone\","
                + " \"radiusDeg\": 20}, \"dataset\": {\"train\": 1, \"validation\": 0, \"test\": 0}}");
        Path out = dir.resolve("one.csv"), outJson = dir.resolve("one-json.csv");

        CliRun text = CliRun.of("dataset", config, "--out", out);
        CliRun json = CliRun.of("dataset", config, "--out", outJson, "--json");

        assertThat(text.exitCode()).as(text.err()).isEqualTo(ExitCodes.OK);
        assertThat(Files.readAllLines(out)).hasSize(2);
        assertThat(text.out()).containsPattern("(?m)^  train\\s+1\\s").contains("at least 2", "wrote " + out);
        assertThat(json.exitCode()).as(json.err()).isEqualTo(ExitCodes.OK);
        JsonNode j = Json.parse(json.out());
        assertThat(j.get("splits").get("train").get("patterns").asInt()).isEqualTo(1);
        assertThat(j.get("pca").isNull()).isTrue();
    }
}
