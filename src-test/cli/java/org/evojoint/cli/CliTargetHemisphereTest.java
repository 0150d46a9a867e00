package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code dataset.targetHemisphere} through the commands: {@code dataset} and {@code evolve} need nothing but the
 * key; the run directory and its net record it; {@code eval} and {@code train} refuse a dataset or net of the
 * other sheet, as they refuse one of the other target.
 */
class CliTargetHemisphereTest {

    @TempDir
    Path dir;

    private Path config(String name, String sheet) {
        return CliRun.write(dir, name + ".json", "{\"limb\": {\"axis\": \"Y\"},"
                + " \"constraint\": {\"type\": \"cone\", \"center\": \"Y\", \"radiusDeg\": 120},"
                + " \"dataset\": {\"sampler\": \"paper\", \"train\": 120, \"validation\": 40, \"test\": 60,"
                + " \"target\": \"corrected\", \"inputMode\": \"quaternion\"" + sheet + "},"
                + " \"evolution\": {\"generations\": 2, \"population\": 4, \"maxHidden\": 3},"
                + " \"training\": {\"maxEpochs\": 10}}");
    }

    @Test
    void theDatasetCommandGeneratesTheCanonicalSheetAndSaysSo() {
        Path canonical = dir.resolve("c.csv"), input = dir.resolve("i.csv");

        CliRun c = CliRun.of("dataset", config("c", ", \"targetHemisphere\": \"canonical\""), "--out", canonical);
        CliRun i = CliRun.of("dataset", config("i", ""), "--out", input);

        assertThat(c.exitCode()).as(c.err()).isEqualTo(ExitCodes.OK);
        assertThat(i.exitCode()).as(i.err()).isEqualTo(ExitCodes.OK);
        assertThat(c.out()).contains("target corrected on the canonical hemisphere, seed 1");
        assertThat(i.out()).contains("target corrected, seed 1").doesNotContain("canonical hemisphere");
        assertThat(DatasetCsv.read(canonical).all().inferTargetHemisphere(TargetKind.CORRECTED))
                .isEqualTo(TargetHemisphere.CANONICAL);
        assertThat(DatasetCsv.read(input).all().inferTargetHemisphere(TargetKind.CORRECTED))
                .isEqualTo(TargetHemisphere.INPUT);
    }

    @Test
    void anEvolvedCanonicalNetRecordsItsSheetAndEvalAndTrainCheckIt() throws Exception {
        Path run = dir.resolve("run"), other = dir.resolve("input.csv");
        Path canonicalConfig = config("c", ", \"targetHemisphere\": \"canonical\"");

        CliRun evolve = CliRun.of("evolve", canonicalConfig, "--out", run, "--quiet", "--threads", "1");

        assertThat(evolve.exitCode()).as(evolve.err()).isEqualTo(ExitCodes.OK);
        JsonNode config = Json.parse(Files.readString(run.resolve("config.json")));
        assertThat(config.get("dataset").get("targetHemisphere").asText()).isEqualTo("canonical");
        JsonNode net = Json.parse(Files.readString(run.resolve("best-net.json")));
        assertThat(net.get("version").asInt()).isEqualTo(3);
        assertThat(net.get("io").get("targetHemisphere").asText()).isEqualTo("canonical");
        assertThat(NetFile.read(run.resolve("best-net.json")).targetHemisphere()).isEqualTo(TargetHemisphere.CANONICAL);

        CliRun eval = CliRun.of("eval", run.resolve("best-net.json"), "--data", run.resolve("dataset.csv"));
        assertThat(eval.exitCode()).as(eval.err()).isEqualTo(ExitCodes.OK);
        assertThat(eval.out()).contains("target corrected on the canonical hemisphere, input mode quaternion");

        // an orientation on the other side is corrected onto the net's sheet
        CliRun correct = CliRun.of("correct", run.resolve("best-net.json"), "-0.5", "0.5", "0.5", "0.5");
        assertThat(correct.exitCode()).as(correct.err()).isEqualTo(ExitCodes.OK);
        assertThat(correct.out()).contains("target corrected on the canonical hemisphere, input mode quaternion")
                .containsPattern("(?m)^  corrected, network\\s+\\(\\+");

        assertThat(CliRun.of("dataset", config("i", ""), "--out", other).exitCode()).isEqualTo(ExitCodes.OK);
        CliRun mismatch = CliRun.of("eval", run.resolve("best-net.json"), "--data", other);
        assertThat(mismatch.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(mismatch.errLines()).containsExactly("evojoint: " + other + ": its targets are on the input"
                + " hemisphere, but the net's are on the canonical hemisphere (io.targetHemisphere)");

        CliRun trainNet = CliRun.of("train", config("i", ""), "--net", run.resolve("best-net.json"), "--out",
                dir.resolve("t1"));
        assertThat(trainNet.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(trainNet.err()).contains("the net's target hemisphere is canonical but the configuration's"
                + " dataset.targetHemisphere is input");
        CliRun trainData = CliRun.of("train", canonicalConfig, "--data", other, "--out", dir.resolve("t2"));
        assertThat(trainData.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(trainData.err()).contains("its targets are on the input hemisphere, but the configuration's"
                + " dataset.targetHemisphere is canonical");
    }
}
