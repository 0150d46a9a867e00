package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.correction.BatchCorrection;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code correct} and {@code eval} with both input modes, the warning about inputs outside a net's training, a file
 * written by {@code evojoint dataset} as {@code correct --in} input, and extreme norms with {@code --normalize}.
 */
class CliCorrectModesTest {

    @TempDir
    static Path dir;

    /** The same trained weights as a raw-quaternion net that records its swing training, and as a swing net. */
    static Path raw, swing, direction;
    static TrainedNets.Fixture fixture;

    /** 40 degrees about X (outside the 20-degree cone about Y), then a 50-degree twist about the limb. */
    static final Quaternion TWISTED = Quaternion.fromAxisAngle(Vec3.X, Math.toRadians(40))
            .multiply(Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(50)));

    @BeforeAll
    static void nets() {
        fixture = TrainedNets.write(dir, TargetKind.CORRECTION);
        NetFile f = fixture.file();
        ObjectNode prov = JsonNodeFactory.instance.objectNode();
        prov.set("config", ConfigWriter.toJson(ConfigReader.read(CliRun.sample(CliRun.REGULAR))));
        raw = dir.resolve("raw.json");
        swing = dir.resolve("swing.json");
        new NetFile(f.network(), f.target(), InputMode.QUATERNION, f.limbAxis(), f.constraint(), prov).write(raw);
        new NetFile(f.network(), f.target(), InputMode.SWING, f.limbAxis(), f.constraint(), prov).write(swing);
        direction = dir.resolve("direction.json");
        new NetFile(f.network(), f.target(), InputMode.DIRECTION, f.limbAxis(), f.constraint(), prov)
                .write(direction);
    }

    private static CliRun correct(Path net, Quaternion q, String... more) {
        Object[] args = new Object[6 + more.length];
        Object[] head = {"correct", net, q.w(), q.x(), q.y(), q.z()};
        System.arraycopy(head, 0, args, 0, 6);
        System.arraycopy(more, 0, args, 6, more.length);
        return CliRun.of(args);
    }

    @Test
    void aSwingNetCorrectsATwistedOrientationAsItsSwingAndSaysWhatItFed() throws Exception {
        Quaternion s = TWISTED.swingTwist(Vec3.Y).swing().canonical();

        JsonNode ofQ = Json.parse(correct(swing, TWISTED, "--json").out());
        JsonNode ofS = Json.parse(correct(swing, s, "--json").out());
        CliRun text = correct(swing, TWISTED);

        assertThat(ofQ.get("inputMode").asText()).isEqualTo("swing");
        assertThat(ofQ.get("networkInput")).isEqualTo(ofS.get("networkInput"));
        assertThat(ofQ.get("angleDeg").asDouble()).isCloseTo(ofS.get("angleDeg").asDouble(),
                org.assertj.core.data.Offset.offset(1e-9));
        assertThat(text.err()).isEmpty();
        assertThat(text.out()).contains("input mode swing", "network input (swing)");
    }

    @Test
    void aDirectionNetIsFedTheLimbDirectionAndSaysSo() throws Exception {
        Quaternion s = TWISTED.swingTwist(Vec3.Y).swing().canonical();
        JsonNode ofQ = Json.parse(correct(direction, TWISTED, "--json").out());
        CliRun text = correct(direction, TWISTED);

        assertThat(ofQ.get("inputMode").asText()).isEqualTo("direction");
        Vec3 u = TWISTED.rotate(Vec3.Y);
        JsonNode fed = ofQ.get("networkInput");
        assertThat(fed.get(0).asDouble()).isZero();
        assertThat(new Vec3(fed.get(1).asDouble(), fed.get(2).asDouble(), fed.get(3).asDouble()).distanceTo(u))
                .isLessThan(1e-12);
        assertThat(Quaternion.of(new double[] {ofQ.get("swing").get(0).asDouble(), ofQ.get("swing").get(1)
                .asDouble(), ofQ.get("swing").get(2).asDouble(), ofQ.get("swing").get(3).asDouble()}, 0)
                .sameRotation(s, 1e-12)).isTrue();
        // the swing net fed the same weights something else: another output
        assertThat(ofQ.get("output")).isNotEqualTo(Json.parse(correct(swing, TWISTED, "--json").out()).get("output"));
        assertThat(text.err()).isEmpty();
        assertThat(text.out()).contains("input mode direction", "network input (limb)", "  swing  ");
        assertThat(Json.readTree(direction).get("version").asInt()).isEqualTo(6);
    }

    @Test
    void aRawNetWarnsAboutATwistedInputInOneLine() {
        CliRun r = correct(raw, TWISTED);

        assertThat(r.exitCode()).isZero();
        assertThat(r.errLines()).containsExactly("evojoint: warning: 1 of 1 inputs lie outside what " + raw
                + " was trained on (pure swings (no twist about the limb) with w >= 0, fed as given: io.inputMode"
                + " quaternion): 1"
                + " with twist about the limb, 0 with w < 0; its corrections of them are unreliable (a net in swing"
                + " mode handles any orientation)");
        assertThat(correct(raw, TWISTED.swingTwist(Vec3.Y).swing().canonical()).err()).isEmpty();
    }

    @Test
    void evalWarnsWithCountsAndUsesTheNetsMode() throws Exception {
        Path uniform = dir.resolve("uniform.json");
        Files.writeString(uniform, Files.readString(CliRun.sample(CliRun.REGULAR))
                .replace("\"sampler\": \"swing\"", "\"sampler\": \"uniform\"")
                .replace("\"target\": \"endpoint\"", "\"target\": \"correction\"")); // the nets' target
        Path csv = dir.resolve("uniform.csv");
        assertThat(CliRun.of("dataset", uniform, "--out", csv).exitCode()).isZero();

        CliRun rawEval = CliRun.of("eval", raw, "--data", csv, "--json");
        CliRun swingEval = CliRun.of("eval", swing, "--data", csv, "--json");

        assertThat(rawEval.errLines()).hasSize(1);
        assertThat(rawEval.err()).matches("(?s)evojoint: warning: \\d+ of 2500 inputs lie outside what .*: \\d+ with"
                + " twist about the limb, \\d+ with w < 0;.*");
        assertThat(swingEval.err()).isEmpty();
        double rawError = Json.parse(rawEval.out()).get("test").get("meanAngularDeg").asDouble();
        double swingError = Json.parse(swingEval.out()).get("test").get("meanAngularDeg").asDouble();
        assertThat(swingError).isLessThan(rawError / 5);
    }

    /** docs/cli.md says correct --in takes a dataset file; its valid column clashed with the added one. */
    @Test
    void aDatasetFileIsCorrectedWithPrefixedColumns() throws Exception {
        Path csv = dir.resolve("data.csv"), out = dir.resolve("data-corrected.csv");
        assertThat(CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", csv).exitCode()).isZero();

        CliRun r = CliRun.of("correct", swing, "--in", csv, "--out", out, "--json");

        assertThat(r.exitCode()).as(r.err()).isZero();
        List<String> lines = Files.readAllLines(out);
        List<String> data = Files.readAllLines(csv);
        assertThat(lines.get(0)).isEqualTo(data.get(0) + ",correct_" + BatchCorrection.ADDED.replace(",", ",correct_"));
        assertThat(lines).hasSize(data.size());
        JsonNode j = Json.parse(r.out());
        assertThat(j.get("rows").asInt()).isEqualTo(data.size() - 1);
        assertThat(j.get("addedColumns").asText()).startsWith("correct_net_w,");
        // the dataset's own validity column and the exact one agree
        for (int i = 1; i < lines.size(); i++) {
            String[] f = lines.get(i).split(",");
            assertThat(f[f.length - 2]).as("line %d", i + 1).isEqualTo(f[9]);
        }
    }

    @Test
    void extremeNormsNormaliseAndAreStatedTruly() throws Exception {
        CliRun tiny = correct(swing, new Quaternion(1e-300, 0, 0, 0));
        CliRun huge = correct(swing, new Quaternion(1e200, 1e200, 0, 0));
        JsonNode tinyNormalised = Json.parse(correct(swing, new Quaternion(1e-300, 0, 0, 0), "--normalize", "--json")
                .out());
        JsonNode hugeNormalised = Json.parse(correct(swing, new Quaternion(1e200, 1e200, 0, 0), "--normalize",
                "--json").out());

        assertThat(tiny.err()).isEqualTo("evojoint: the quaternion (1.0E-300, 0.0, 0.0, 0.0) is not of unit length"
                + " (norm 1.0E-300); pass --normalize to normalise it\n");
        assertThat(huge.err()).contains("(norm 1.414213562373095E200)");
        assertThat(tinyNormalised.get("input").toString()).isEqualTo("[1.0,0.0,0.0,0.0]");
        assertThat(hugeNormalised.get("input").get(0).asDouble()).isCloseTo(Math.sqrt(0.5),
                org.assertj.core.data.Offset.offset(1e-15));
    }
}
