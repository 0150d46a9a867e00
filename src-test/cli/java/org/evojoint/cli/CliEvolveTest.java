package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.TrainingRun;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** evolve, resume and train as a user runs them, and the run-directory faults they must refuse or mend. */
class CliEvolveTest {

    private static final String TINY = "{\"name\": \"tiny\", \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
            + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30, \"seed\": 5},"
            + " \"evolution\": {\"maxHidden\": 4, \"population\": 6, \"generations\": 3, \"seed\": 3},"
            + " \"training\": {\"maxEpochs\": 20}}";

    @Test
    void evolvePrintsTheResultFromItsFieldsAndJsonIsTheSummaryFile(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY), dir = tmp.resolve("run");

        CliRun text = CliRun.of("evolve", config, "--out", dir, "-q", "-t", "2");
        CliRun json = CliRun.of("evolve", config, "--out", tmp.resolve("run2"), "-q", "--json");

        assertThat(text.exitCode()).as(text.err()).isZero();
        JsonNode summary = Json.readTree(dir.resolve(EvolutionRun.SUMMARY));
        JsonNode net = summary.get("network");
        assertThat(text.out()).contains(String.format(java.util.Locale.ROOT,
                "best network: generation %d, fitness %.6f, %d hidden nodes, %d links, %d epochs",
                summary.get("bestGeneration").asInt(), summary.get("fitness").asDouble(), net.get("hidden").asInt(),
                net.get("links").asInt(), net.get("epochs").asInt()))
                .containsPattern("(?m)^  test\\s+30\\s").contains("3 generations of 6", "(2 threads)");
        JsonNode test = summary.get("metrics").get("test");
        assertThat(text.out()).contains("mean pyth raw", "mean 4d raw").contains(String.format(java.util.Locale.ROOT,
                "%13.6g %13.6g", test.get("meanDistance4d").asDouble(), test.get("maxDistance4d").asDouble()));
        assertThat(test.get("meanDistance4d").asDouble()).isPositive()
                .isLessThanOrEqualTo(test.get("maxDistance4d").asDouble());
        assertThat(test.has("meanPythagoreanRaw")).isTrue();
        assertThat(json.exitCode()).isZero();
        assertThat(json.out()).isEqualTo(Files.readString(tmp.resolve("run2").resolve(EvolutionRun.SUMMARY)));
        assertThat(dir.resolve(EvolutionRun.DATASET)).exists();

        CliRun again = CliRun.of("resume", dir, "--json");
        assertThat(again.exitCode()).isZero();
        assertThat(again.err()).contains("already complete");
        ObjectNode a = (ObjectNode) Json.parse(again.out()), s = ((ObjectNode) summary).deepCopy();
        assertThat(a).isEqualTo(s);
    }

    @Test
    void aLockedRunDirectoryIsRefusedForcedOrNot(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY), dir = tmp.resolve("run");
        try (EvolutionRun first = EvolutionRun.create(ConfigReader.read(config), dir, false)) {
            byte[] before = Files.readAllBytes(dir.resolve(EvolutionRun.CONFIG));

            for (CliRun r : new CliRun[] {CliRun.of("evolve", config, "--out", dir, "--force", "-q", "--seed", "9"),
                    CliRun.of("resume", dir, "-q")}) {
                assertThat(r.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
                assertThat(r.errLines()).hasSize(1);
                assertThat(r.err()).startsWith("evojoint: " + dir).contains("in use");
            }

            assertThat(Files.readAllBytes(dir.resolve(EvolutionRun.CONFIG))).isEqualTo(before);
            assertThat(first.run(1, org.evojoint.evolution.EvolutionListener.NONE).completed()).isTrue();
        }
    }

    @Test
    void resumeRemovesLeftoverTemporaryFilesAndSaysSo(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY), dir = tmp.resolve("run");
        assertThat(CliRun.of("evolve", config, "--out", dir, "-q").exitCode()).isZero();
        Files.delete(dir.resolve(EvolutionRun.SUMMARY)); // as if killed after the last checkpoint
        Path leftover = Files.writeString(dir.resolve(".summary.json.k3j2h1g0f9.tmp"), "{\"na");

        CliRun r = CliRun.of("resume", dir, "-q");

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).contains("removed 1 temporary file(s)", ".summary.json.k3j2h1g0f9.tmp");
        assertThat(leftover).doesNotExist();
        assertThat(dir.resolve(EvolutionRun.SUMMARY)).exists();
    }

    @Test
    void resumeRefusesAnAlteredCheckpointInOneLine(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY.replace("\"generations\": 3", "\"generations\": 9"));
        Path dir = tmp.resolve("run");
        assertThat(CliRun.of("evolve", config, "--out", dir, "-q", "--generations", "2").exitCode()).isZero();
        // a run of 2 generations, its config edited back to 9 would be refused by the digest; alter the checkpoint
        Path cp = dir.resolve(EvolutionRun.CHECKPOINT);
        ObjectNode root = (ObjectNode) Json.readTree(cp);
        ((ObjectNode) root.get("population").get(1)).put("fitness", 0.9);
        Files.writeString(cp, Json.write(root));
        Files.delete(dir.resolve(EvolutionRun.SUMMARY));

        CliRun r = CliRun.of("resume", dir, "-q");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).startsWith("evojoint: " + cp + ": the checksum does not match");
    }

    @Test
    void trainRefusesADatasetWhoseTargetsAreOfAnotherKind(@TempDir Path tmp) throws Exception {
        TrainedNets.Fixture corrected = TrainedNets.write(tmp, TargetKind.CORRECTED);
        TrainedNets.Fixture correction = TrainedNets.write(tmp, TargetKind.CORRECTION);
        Path regular = correctionSample(tmp);

        CliRun bad = CliRun.of("train", regular, "--data", corrected.csv(), "--out", tmp.resolve("bad"));
        CliRun good = CliRun.of("train", regular, "--data", correction.csv(), "--out", tmp.resolve("good"), "--json");

        assertThat(bad.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(bad.errLines()).containsExactly("evojoint: " + corrected.csv() + ": its targets are corrected"
                + " quaternions, but the configuration's dataset.target is correction");
        assertThat(tmp.resolve("bad")).doesNotExist();
        assertThat(good.exitCode()).as(good.err()).isZero();
        JsonNode s = Json.parse(good.out());
        assertThat(s.get("metrics").get("train").get("patterns").asInt()).isEqualTo(TrainedNets.TRAIN);
        assertThat(s.get("hidden").asInt()).isEqualTo(20);
    }

    @Test
    void trainRefusesAnInitialNetOfAnotherInputMode(@TempDir Path tmp) throws Exception {
        TrainedNets.Fixture raw = TrainedNets.write(tmp, TargetKind.CORRECTION); // a quaternion-mode net
        Path regular = correctionSample(tmp); // dataset.inputMode direction, the default
        ObjectNode quaternion = (ObjectNode) Json.readTree(regular);
        ((ObjectNode) quaternion.get("dataset")).put("inputMode", "quaternion");
        Path rawConfig = CliRun.write(tmp, "raw.json", Json.write(quaternion));

        CliRun bad = CliRun.of("train", regular, "--net", raw.net(), "--data", raw.csv(), "--out", tmp.resolve("bad"));
        CliRun good = CliRun.of("train", rawConfig, "--net", raw.net(), "--data", raw.csv(), "--out",
                tmp.resolve("good"), "--json");

        assertThat(bad.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(bad.errLines()).containsExactly("evojoint: " + raw.net() + ": the net's input mode is quaternion"
                + " but the configuration's dataset.inputMode is direction");
        assertThat(tmp.resolve("bad")).doesNotExist();
        assertThat(good.exitCode()).as(good.err()).isZero();
        assertThat(NetFile.read(tmp.resolve("good").resolve("trained-net.json")).inputMode())
                .isEqualTo(InputMode.QUATERNION);
    }

    @Test
    void trainReportsFromTheTypedSummary(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json",
                TINY.replace("\"maxEpochs\": 20", "\"maxEpochs\": 20, \"hidden\": 3"));

        CliRun r = CliRun.of("train", config, "--out", tmp.resolve("t"));

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).containsPattern("trained 3 hidden nodes, 24 links for 20 epochs in [0-9.]+ s; training MSE")
                .containsPattern("(?m)^  validation\\s+30\\s");
        assertThat(Files.readAllLines(tmp.resolve("t").resolve("training.csv"))).hasSize(1 + 21);
    }

    @Test
    void aNetTrainedWithABoundaryShareRecordsItAndEvalWarnsAsForOneTrainedWithout(@TempDir Path tmp)
            throws Exception {
        // fed the orientation itself, so that eval reads the training domain from the net's provenance
        String plain = TINY.replace("\"seed\": 5}", "\"seed\": 5, \"inputMode\": \"quaternion\"}");
        Path config = CliRun.write(tmp, "focus.json", plain.replace("\"seed\": 5,",
                "\"seed\": 5, \"boundaryShare\": 0.5, \"boundaryBandDeg\": 8,"));
        Path plainConfig = CliRun.write(tmp, "plain.json", plain);
        Path dir = tmp.resolve("focus"), plainDir = tmp.resolve("plain"), csv = tmp.resolve("d.csv");

        CliRun train = CliRun.of("train", config, "--out", dir);
        CliRun trainPlain = CliRun.of("train", plainConfig, "--out", plainDir);
        CliRun data = CliRun.of("dataset", config, "--out", csv);
        CliRun eval = CliRun.of("eval", dir.resolve(TrainingRun.NET), "--data", csv);
        CliRun evalPlain = CliRun.of("eval", plainDir.resolve(TrainingRun.NET), "--data", csv);

        assertThat(train.exitCode()).as(train.err()).isZero();
        assertThat(trainPlain.exitCode()).as(trainPlain.err()).isZero();
        JsonNode recorded = Json.readTree(dir.resolve(TrainingRun.NET)).get("provenance").get("config").get("dataset");
        assertThat(recorded.get("boundaryShare").asDouble()).isEqualTo(0.5);
        assertThat(recorded.get("boundaryBandDeg").asDouble()).isEqualTo(8);
        assertThat(Files.readString(dir.resolve(EvolutionRun.CONFIG))).contains("\"boundaryShare\" : 0.5");
        assertThat(Files.readString(plainDir.resolve(EvolutionRun.CONFIG))).doesNotContain("boundary");
        assertThat(data.exitCode()).as(data.err()).isZero();
        assertThat(eval.exitCode()).as(eval.err()).isZero();
        assertThat(evalPlain.exitCode()).as(evalPlain.err()).isZero();
        assertThat(eval.err().replace(dir.toString(), "NET")).isEqualTo(evalPlain.err().replace(plainDir.toString(),
                "NET"));
    }

    /** The regular sample with the fixtures' target, the correction (the sample's own is the endpoint). */
    private static Path correctionSample(Path tmp) throws IOException {
        return CliRun.write(tmp, "regular-correction.json", Files.readString(CliRun.sample(CliRun.REGULAR))
                .replace("\"target\": \"endpoint\"", "\"target\": \"correction\""));
    }
}
