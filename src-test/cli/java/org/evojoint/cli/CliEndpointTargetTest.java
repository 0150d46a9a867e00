package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.TrainingRun;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code dataset.target: "endpoint"} through evolve, train, eval and the refusals, as a user runs them. */
class CliEndpointTargetTest {

    private static final String TINY = "{\"name\": \"tiny\", \"limb\": {\"axis\": \"X\"}, \"constraint\": {\"type\":"
            + " \"polygon\", \"center\": \"X\", \"vertices\": [[1, 0.5, 0.5], [1, -0.5, 0.3], [1, 0.1, 0],"
            + " [1, -0.4, -0.5], [1, 0.5, -0.4]]},"
            + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 40, \"seed\": 5, \"target\": \"endpoint\"},"
            + " \"evolution\": {\"maxHidden\": 4, \"population\": 6, \"generations\": 3, \"seed\": 3},"
            + " \"training\": {\"maxEpochs\": 20}}";

    @Test
    void anEvolvedEndpointNetsTestErrorIsWhatEvalPrintsForItsDataset(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY), dir = tmp.resolve("run");

        CliRun evolve = CliRun.of("evolve", config, "--out", dir, "-q");

        assertThat(evolve.exitCode()).as(evolve.err()).isZero();
        NetFile net = NetFile.read(dir.resolve(EvolutionRun.BEST_NET));
        assertThat(net.target()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(Json.readTree(dir.resolve(EvolutionRun.BEST_NET)).get("version").asInt()).as("fed the direction, the default").isEqualTo(6);
        assertThat(DatasetCsv.read(dir.resolve(EvolutionRun.DATASET)).all().inferTarget())
                .isEqualTo(TargetKind.ENDPOINT);
        JsonNode test = Json.readTree(dir.resolve(EvolutionRun.SUMMARY)).get("metrics").get("test");

        CliRun eval = CliRun.of("eval", dir.resolve(EvolutionRun.BEST_NET), "--data", dir.resolve(EvolutionRun.DATASET),
                "--json");

        assertThat(eval.exitCode()).as(eval.err()).isZero();
        JsonNode printed = Json.parse(eval.out()).get("test");
        assertThat(printed.get("meanPythagorean").asDouble()).isEqualTo(test.get("meanPythagorean").asDouble())
                .isPositive().isLessThan(2);
        assertThat(printed.get("meanAngularDeg").asDouble()).isEqualTo(test.get("meanAngularDeg").asDouble());
        assertThat(printed.get("sse").asDouble()).isEqualTo(test.get("sse").asDouble());
        assertThat(printed.get("patterns").asInt()).isEqualTo(40);

        // the valid-pose tools work on it unchanged: the boundary jump, and a calibrated dead zone (version 5 still)
        Path zoned = tmp.resolve("zoned.json");
        CliRun jump = CliRun.of("eval", dir.resolve(EvolutionRun.BEST_NET), "--data", dir.resolve(EvolutionRun.DATASET),
                "--json", "--boundary-jump", "--jump-pairs", "50");
        CliRun calibrate = CliRun.of("calibrate", dir.resolve(EvolutionRun.BEST_NET), "--data",
                dir.resolve(EvolutionRun.DATASET), "--out", zoned);
        assertThat(jump.exitCode()).as(jump.err()).isZero();
        assertThat(Json.parse(jump.out()).get("boundaryJump").get("maxNetDeg").asDouble()).isFinite().isPositive();
        assertThat(calibrate.exitCode()).as(calibrate.err()).isZero();
        assertThat(Json.readTree(zoned).get("version").asInt()).as("fed the direction, the default").isEqualTo(6);
        assertThat(NetFile.read(zoned).deadZone().active()).isTrue();
        CliRun zonedEval = CliRun.of("eval", zoned, "--data", dir.resolve(EvolutionRun.DATASET), "--json");
        assertThat(zonedEval.exitCode()).as(zonedEval.err()).isZero();
        // the zone starts at the 99.5th percentile of the validation split's valid turns: they are left alone
        assertThat(Json.parse(zonedEval.out()).get("validation").get("validTurns").get("shareBelow025Deg").asDouble())
                .isGreaterThanOrEqualTo(0.99);
    }

    @Test
    void trainWritesAnEndpointNetAndRefusesTheCanonicalHemisphere(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY);
        Path canonical = CliRun.write(tmp, "canonical.json", TINY.replace("\"target\": \"endpoint\"",
                "\"target\": \"endpoint\", \"targetHemisphere\": \"canonical\""));

        CliRun good = CliRun.of("train", config, "--out", tmp.resolve("good"), "--json");
        CliRun bad = CliRun.of("train", canonical, "--out", tmp.resolve("bad"));

        assertThat(good.exitCode()).as(good.err()).isZero();
        NetFile net = NetFile.read(tmp.resolve("good").resolve(TrainingRun.NET));
        assertThat(net.target()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(net.targetHemisphere()).isEqualTo(TargetHemisphere.INPUT);
        assertThat(bad.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(bad.errLines()).containsExactly("evojoint: " + canonical + ": dataset.targetHemisphere:"
                + " \"canonical\" cannot be combined with dataset.target \"endpoint\" (a limb direction has no second"
                + " quaternion); use \"input\"");
    }

    @Test
    void trainRefusesADatasetOfAnotherKindForAnEndpointConfiguration(@TempDir Path tmp) throws Exception {
        Path config = CliRun.write(tmp, "tiny.json", TINY);
        TrainedNets.Fixture correction = TrainedNets.write(tmp, TargetKind.CORRECTION);

        CliRun bad = CliRun.of("train", config, "--data", correction.csv(), "--out", tmp.resolve("bad"));

        assertThat(bad.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(bad.errLines()).containsExactly("evojoint: " + correction.csv() + ": its targets are correction"
                + " quaternions, but the configuration's dataset.target is endpoint");
    }
}
