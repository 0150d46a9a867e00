package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.constraint.Correction;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** {@code evojoint correct NET W X Y Z}: one orientation corrected by a real trained net and exactly. */
class CliCorrectTest {

    @TempDir
    static Path dir;

    static TrainedNets.Fixture correction, corrected, endpoint;

    /** Invalid: the limb (Y) is turned 70 degrees about X, 50 degrees outside the 20-degree cone. */
    static final Quaternion OUTSIDE = Quaternion.fromAxisAngle(new Vec3(1, 0, 0), Math.toRadians(70));
    /** Valid: 10 degrees about Z, then 30 about Y (a twist, which does not move the limb). */
    static final Quaternion INSIDE = Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(10))
            .multiply(Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(30)));

    @BeforeAll
    static void trainNets() {
        correction = TrainedNets.write(dir, TargetKind.CORRECTION);
        corrected = TrainedNets.write(dir, TargetKind.CORRECTED);
        endpoint = TrainedNets.write(dir, TargetKind.ENDPOINT);
    }

    private static TrainedNets.Fixture fixture(TargetKind kind) {
        return kind == TargetKind.CORRECTION ? correction : kind == TargetKind.CORRECTED ? corrected : endpoint;
    }

    private static JsonNode json(Path net, Quaternion q, String... more) throws Exception {
        Object[] args = new Object[7 + more.length];
        Object[] head = {"correct", net, q.w(), q.x(), q.y(), q.z(), "--json"};
        System.arraycopy(head, 0, args, 0, 7);
        System.arraycopy(more, 0, args, 7, more.length);
        CliRun r = CliRun.of(args);
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).isEmpty();
        return Json.parse(r.out());
    }

    private static Quaternion quaternion(JsonNode a) {
        return new Quaternion(a.get(0).asDouble(), a.get(1).asDouble(), a.get(2).asDouble(), a.get(3).asDouble());
    }

    @ParameterizedTest
    @EnumSource(TargetKind.class)
    void exactCorrectionIsTheJointsAndTheNetworkPartMatchesMetrics(TargetKind kind) throws Exception {
        TrainedNets.Fixture f = fixture(kind);
        NetFile net = NetFile.read(f.net());
        for (Quaternion q : new Quaternion[] {OUTSIDE, INSIDE, OUTSIDE.negate()}) {
            JsonNode j = json(f.net(), q);
            Correction exact = net.joint().correct(q);

            assertThat(quaternion(j.get("input"))).isEqualTo(q);
            assertThat(j.get("target").asText()).isEqualTo(kind.label());
            assertThat(quaternion(j.get("exact").get("correction"))).isEqualTo(exact.correction());
            assertThat(quaternion(j.get("exact").get("corrected"))).isEqualTo(exact.corrected());
            assertThat(j.get("valid").asBoolean()).isEqualTo(exact.valid()).isEqualTo(q == INSIDE);

            double[] raw = new double[4];
            net.network().newQuery().evaluate(q.toArray(), 0, raw, 0);
            assertThat(quaternion(j.get("output"))).isEqualTo(Quaternion.of(raw, 0));
            Quaternion o = Quaternion.of(raw, 0).normalize();
            Quaternion netCorrected = kind == TargetKind.CORRECTION ? o.multiply(q) : o;
            if (kind == TargetKind.ENDPOINT) { // the minimal turn from the endpoint to the output's direction
                Vec3 b = new Vec3(raw[1], raw[2], raw[3]);
                netCorrected = Quaternion.between(q.rotate(net.limbAxis()), b).multiply(q);
            }
            assertThat(quaternion(j.get("network").get("corrected")).equals(netCorrected, 1e-15)).isTrue();
            assertThat(quaternion(j.get("network").get("correction")).multiply(q).equals(netCorrected, 1e-15))
                    .isTrue();

            // a one-pattern dataset evaluated by Metrics gives the same angle, distance and classification
            Quaternion target = kind == TargetKind.CORRECTION ? exact.correction() : exact.corrected();
            if (kind == TargetKind.ENDPOINT) {
                Vec3 b = exact.corrected().rotate(net.limbAxis());
                target = new Quaternion(0, b.x(), b.y(), b.z());
            }
            PatternSet one = PatternSet.of(column(q), column(target), new boolean[] {exact.valid()});
            ErrorReport m = Metrics.evaluate(one, column(Quaternion.of(raw, 0)), kind, net.limbAxis(), 1.0);
            assertThat(j.get("angleDeg").asDouble()).isEqualTo(m.meanAngularDeg());
            assertThat(j.get("endpointDistance").asDouble()).isEqualTo(m.meanPythagorean());
            assertThat(j.get("networkInvalid").asBoolean())
                    .isEqualTo(m.confusion().truePositive() + m.confusion().falsePositive() == 1);
            assertThat(j.get("thresholdDeg").asDouble()).isEqualTo(1.0);
        }
    }

    private static double[][] column(Quaternion q) {
        return new double[][] {{q.w()}, {q.x()}, {q.y()}, {q.z()}};
    }

    @Test
    void textShowsBothCorrectionsAndTheComparison() {
        CliRun r = CliRun.of("correct", correction.net(), OUTSIDE.w(), OUTSIDE.x(), OUTSIDE.y(), OUTSIDE.z());

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("correction of " + OUTSIDE + " by " + correction.net())
                .contains("target correction", "input (w, x, y, z)", "network output (raw)", "correction, network",
                        "correction, exact", "corrected, network", "corrected, exact",
                        "angle between the network-corrected and the exact corrected orientation: ",
                        "endpoint distance (Pythagorean error, limb length 1): ",
                        "input valid: no (the exact correction turns by 50.000000 deg)",
                        "network classifies it: ")
                // the exact correction turns the limb back 50 degrees about X
                .containsPattern("correction, exact +\\(\\+0\\.90630779, -0\\.42261826, \\+0\\.00000000, \\+0\\.00000000\\)")
                .doesNotContain("(normalised)");
        assertThat(CliRun.of("correct", correction.net(), 1, 0, 0, 0).out()).contains("input valid: yes");
    }

    @Test
    void negativeNumbersArePositionalValues() throws Exception {
        for (String[] q : new String[][] {{"-0.5", "0.5", "-0.5", "0.5"}, {"-1", "-0", "-0.0", "0"},
                {"-.5", "-5e-1", "0.5", "-0.5"}}) {
            CliRun r = CliRun.of("correct", correction.net(), q[0], q[1], q[2], q[3], "--json");

            assertThat(r.exitCode()).as(r.err()).isZero();
            JsonNode given = Json.parse(r.out()).get("given");
            for (int c = 0; c < 4; c++) {
                assertThat(given.get(c).asDouble()).isEqualTo(Double.parseDouble(q[c]));
            }
        }
        // options may come first or between the numbers
        assertThat(CliRun.of("correct", "--json", correction.net(), "-0.5", "-0.5", "--normalize", "-0.5", "-0.5")
                .exitCode()).isZero();
    }

    @Test
    void normalizeScalesTheInputAndSaysSo() throws Exception {
        JsonNode j = json(correction.net(), new Quaternion(2, 0, 0, -2), "--normalize");
        CliRun text = CliRun.of("correct", correction.net(), 2, 0, 0, -2, "--normalise");

        assertThat(quaternion(j.get("given"))).isEqualTo(new Quaternion(2, 0, 0, -2));
        assertThat(quaternion(j.get("input"))).isEqualTo(new Quaternion(2, 0, 0, -2).normalize());
        assertThat(quaternion(j.get("exact").get("corrected")))
                .isEqualTo(NetFile.read(correction.net()).joint().correct(new Quaternion(2, 0, 0, -2).normalize())
                        .corrected());
        assertThat(text.exitCode()).as(text.err()).isZero();
        assertThat(text.out()).contains("(+0.70710678, +0.00000000, +0.00000000, -0.70710678) (normalised)");
    }

    @Test
    void polygonConstraintsWork() throws Exception {
        org.evojoint.config.RunConfig shoulder = org.evojoint.config.ConfigReader.read(CliRun.sample(CliRun.IRREGULAR));
        Path net = dir.resolve("shoulder.json");
        NetFile f = correction.file();
        new NetFile(f.network(), f.target(), shoulder.limbAxis(), shoulder.constraint(), null).write(net);

        JsonNode j = json(net, OUTSIDE);

        assertThat(quaternion(j.get("exact").get("correction"))).isEqualTo(shoulder.joint().correct(OUTSIDE).correction());
    }

    @Test
    void helpListsArgumentsAndOptions() {
        for (Object[] args : new Object[][] {{"correct", "--help"}, {"help", "correct"}}) {
            CliRun r = CliRun.of(args);

            assertThat(r.exitCode()).isZero();
            assertThat(r.out()).contains("Usage: evojoint correct", "NET.json W X Y Z", "--normalize", "--json",
                    "evojoint correct net.json 0.5 -0.5 0.5 -0.5");
        }
        assertThat(CliRun.of("--help").out()).contains("eval", "correct");
    }

    @Test
    void correctedTargetOutputsTheOrientationItself() throws Exception {
        JsonNode j = json(corrected.net(), OUTSIDE);

        Quaternion o = quaternion(j.get("output")).normalize();

        assertThat(quaternion(j.get("network").get("corrected"))).isEqualTo(o);
        // the exact corrected orientation is about 20 degrees from Y; the trained net gets near it
        assertThat(j.get("angleDeg").asDouble()).isLessThan(45);
    }
}
