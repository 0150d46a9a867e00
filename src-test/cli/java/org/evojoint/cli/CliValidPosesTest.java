package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.OptionalDouble;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.config.TrainingConfig;
import org.evojoint.correction.BoundaryJump;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.io.Json;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.metrics.ValidTurns;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.random.Rng;
import org.evojoint.training.TrainingResult;
import org.evojoint.training.WeightInit;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Valid poses in the CLI: eval's turns of valid orientations, errors by class and boundary jump equal the
 * library's; calibrate writes a version-4 net whose dead zone is the calibration of the validation split's valid
 * turns; eval and correct apply it (and eval --no-dead-zone does not); bad options in one line.
 */
class CliValidPosesTest {

    @TempDir
    static Path dir;

    static Path net, csv;
    static Dataset data;

    /** A 4-4-4 net trained briefly on a balanced dataset of the regular cone (half the patterns valid). */
    @BeforeAll
    static void train() {
        RunConfig rc = ConfigReader.read(CliRun.sample(CliRun.REGULAR));
        DatasetSpec d = rc.dataset();
        DatasetSpec balanced = new DatasetSpec(d.sampler(), 200, 200, 200, d.hemisphere(), TargetKind.CORRECTION,
                OptionalDouble.of(0.5), d.seed());
        data = DatasetGenerator.generate(rc.joint(), balanced);
        Topology t = Topology.layered(4, 4, 4, Activation.LOGISTIC, Activation.IDENTITY);
        double[] initial = WeightInit.initialize(t, WeightInit.UNIFORM, 0.1, Rng.seeded(7));
        TrainingResult trained = TrainingConfig.DEFAULT.trainer().train(t, initial, data.train(), 100, 0.1);
        net = dir.resolve("net.json");
        csv = dir.resolve("data.csv");
        new NetFile(Network.of(t, trained.params()), TargetKind.CORRECTION, rc.limbAxis(), rc.constraint(), null)
                .write(net);
        DatasetCsv.write(data, csv);
    }

    private static double[] turns(NetFile nf, PatternSet set) {
        return Metrics.turns(set, nf.network().forward(set.inputs(), set.size()), nf.target(), nf.inputMode(),
                nf.limbAxis(), nf.deadZone());
    }

    @Test
    void evalReportsTheValidTurnsAndTheErrorsByClassAsTheLibraryComputesThem() throws Exception {
        NetFile nf = NetFile.read(net);
        CliRun r = CliRun.of("eval", net, "--data", csv, "--json");

        assertThat(r.exitCode()).as(r.err()).isZero();
        JsonNode j = Json.parse(r.out());
        assertThat(j.has("boundaryJump")).isFalse();
        for (Split s : Split.values()) {
            PatternSet set = data.split(s);
            ValidTurns t = ValidTurns.of(set, turns(nf, set));
            JsonNode v = j.get(s.label()).get("validTurns");
            assertThat(v.get("count").asInt()).isEqualTo(t.count()).isEqualTo(100);
            assertThat(v.get("medianDeg").asDouble()).isEqualTo(t.medianDeg()).isPositive();
            assertThat(v.get("p90Deg").asDouble()).isEqualTo(t.p90Deg());
            assertThat(v.get("p99Deg").asDouble()).isEqualTo(t.p99Deg());
            assertThat(v.get("maxDeg").asDouble()).isEqualTo(t.maxDeg());
            assertThat(v.get("shareBelow025Deg").asDouble()).isEqualTo(t.shareBelow());
            double[][] o = nf.network().forward(set.inputs(), set.size());
            for (boolean valid : new boolean[] {false, true}) {
                assertThat(Json.write(j.get(s.label()).get(valid ? "validPatterns" : "invalidPatterns")))
                        .isEqualTo(Json.write(ErrorReportJson.of(Metrics.evaluateClass(set, o, valid, nf.target(),
                                TargetHemisphere.INPUT, InputMode.QUATERNION, nf.limbAxis(), 1, DeadZone.NONE))));
            }
        }
        CliRun text = CliRun.of("eval", net, "--data", csv);
        ValidTurns t = ValidTurns.of(data.test(), turns(nf, data.test()));
        assertThat(text.out()).contains("turns of valid orientations, degrees", "by class: invalid patterns")
                .doesNotContain("dead zone", "boundary jump");
        assertThat(text.out().lines()).contains(String.format(Locale.ROOT,
                "  %-10s %9d %11.4g %11.4g %11.4g %11.4g %10.2f%%", "test", t.count(), t.medianDeg(), t.p90Deg(),
                t.p99Deg(), t.maxDeg(), 100 * t.shareBelow()));
    }

    @Test
    void evalMeasuresTheBoundaryJumpAsTheLibraryDoes() throws Exception {
        CliRun r = CliRun.of("eval", net, "--data", csv, "--json", "--boundary-jump", "--jump-pairs", "300",
                "--jump-delta", "0.1", "--jump-seed", "4");

        assertThat(r.exitCode()).as(r.err()).isZero();
        JsonNode j = Json.parse(r.out()).get("boundaryJump");
        BoundaryJump b = BoundaryJump.measure(new NetworkCorrector(NetFile.read(net)), 300, 0.1, 4);
        assertThat(j.get("pairs").asInt()).isEqualTo(b.pairs()).isGreaterThan(290);
        assertThat(j.get("skipped").asInt()).isEqualTo(b.skipped());
        assertThat(j.get("deltaDeg").asDouble()).isEqualTo(0.1);
        assertThat(j.get("maxNetDeg").asDouble()).isEqualTo(b.maxNetDeg());
        assertThat(j.get("meanNetDeg").asDouble()).isEqualTo(b.meanNetDeg());
        assertThat(j.get("maxExactDeg").asDouble()).isEqualTo(b.maxExactDeg());
        assertThat(j.get("meanExactDeg").asDouble()).isEqualTo(b.meanExactDeg());
        assertThat(CliRun.of("eval", net, "--data", csv, "--boundary-jump").out())
                .contains("boundary jump (2000 pairs 0.05 deg either side of the boundary");
    }

    @Test
    void calibrateWritesTheValidationSplitsCalibrationAndEvalAndCorrectApplyIt() throws Exception {
        Path out = dir.resolve("calibrated.json");
        CliRun r = CliRun.of("calibrate", net, "--data", csv, "--out", out, "--percentile", "99", "--ratio", "3");

        assertThat(r.exitCode()).as(r.err()).isZero();
        NetFile plain = NetFile.read(net), zoned = NetFile.read(out);
        PatternSet validation = data.validation();
        double[] all = turns(plain, validation);
        double[] valid = new double[100];
        for (int i = 0, k = 0; i < validation.size(); i++) {
            if (validation.valid(i)) {
                valid[k++] = all[i];
            }
        }
        DeadZone expected = DeadZone.calibrate(valid, 99, 3);
        assertThat(zoned.deadZone()).isEqualTo(expected);
        assertThat(expected.endDeg()).isEqualTo(3 * expected.startDeg());
        assertThat(Json.parse(Files.readString(out)).get("version").asInt()).isEqualTo(4);
        assertThat(zoned.network().parameters()).containsExactly(plain.network().parameters());
        assertThat(zoned.provenance().get("deadZoneCalibration").get("validPatterns").asInt()).isEqualTo(100);
        assertThat(r.out()).startsWith("dead zone " + expected.startDeg() + " to " + expected.endDeg() + " deg")
                .contains("wrote " + out);

        // eval applies it: 99 % of the validation split's valid patterns left alone, and --no-dead-zone does not
        JsonNode withZone = Json.parse(CliRun.of("eval", out, "--data", csv, "--json").out());
        JsonNode without = Json.parse(CliRun.of("eval", out, "--data", csv, "--json", "--no-dead-zone").out());
        JsonNode before = Json.parse(CliRun.of("eval", net, "--data", csv, "--json").out());
        assertThat(withZone.get("validation").get("validTurns").get("shareBelow025Deg").asDouble())
                .isGreaterThanOrEqualTo(0.99);
        assertThat(Json.write(without)).isEqualTo(Json.write(before));
        assertThat(withZone.get("test").get("validTurns").get("medianDeg").asDouble()).isEqualTo(0.0);
        assertThat(CliRun.of("eval", out, "--data", csv).out()).contains("(dead zone "
                + EvalReport.plain(expected.startDeg()) + " to " + EvalReport.plain(expected.endDeg())
                + " deg applied)");

        // correct: a valid orientation turned less than the zone's start comes back exactly
        for (int i = 0; i < data.test().size(); i++) {
            Quaternion q = data.test().input(i);
            if (data.test().valid(i) && Math.toDegrees(turns(plain, single(data.test(), i))[0]) < expected.startDeg()) {
                CliRun c = CliRun.of("correct", out, "--json", q.w(), q.x(), q.y(), q.z());
                assertThat(c.exitCode()).as(c.err()).isZero();
                JsonNode n = Json.parse(c.out()), corrected = n.get("network").get("corrected");
                assertThat(n.get("networkTurnDeg").asDouble()).isEqualTo(0.0);
                assertThat(new Quaternion(corrected.get(0).asDouble(), corrected.get(1).asDouble(),
                        corrected.get(2).asDouble(), corrected.get(3).asDouble())).isEqualTo(q);
                JsonNode p = Json.parse(CliRun.of("correct", net, "--json", q.w(), q.x(), q.y(), q.z()).out());
                assertThat(p.get("networkTurnDeg").asDouble()).isPositive();
                return;
            }
        }
        throw new AssertionError("no valid test orientation below the zone's start");
    }

    private static PatternSet single(PatternSet set, int i) {
        return new PatternSet.Builder(1).add(set.input(i).toArray(), set.target(i).toArray(), set.valid(i)).build();
    }

    @Test
    void badOptionsAreRefusedInOneLine() {
        Path out = dir.resolve("never.json");
        Object[][] bad = {
            {ExitCodes.USAGE, "--ratio must be above 1, got 1.0", new Object[] {"calibrate", net, "--data", csv,
                "--out", out, "--ratio", "1"}},
            {ExitCodes.USAGE, "--percentile must be in [0, 100], got 101.0", new Object[] {"calibrate", net,
                "--data", csv, "--out", out, "--percentile", "101"}},
            {ExitCodes.USAGE, "--jump-delta must be in (0, 5] degrees, got 0.0", new Object[] {"eval", net,
                "--data", csv, "--boundary-jump", "--jump-delta", "0"}},
            {ExitCodes.USAGE, "--jump-pairs must be at least 1, got 0", new Object[] {"eval", net, "--data", csv,
                "--boundary-jump", "--jump-pairs", "0"}},
        };
        for (Object[] b : bad) {
            CliRun r = CliRun.of((Object[]) b[2]);
            assertThat(r.exitCode()).as(r.err()).isEqualTo(b[0]);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).contains((String) b[1]);
        }
        assertThat(Files.exists(out)).isFalse();
    }

    @Test
    void aValidationSplitWithoutValidPatternsIsRefused() throws Exception {
        PatternSet v = data.validation();
        PatternSet.Builder b = new PatternSet.Builder(v.size());
        for (int i = 0; i < v.size(); i++) {
            if (!v.valid(i)) {
                b.add(v.input(i).toArray(), v.target(i).toArray(), false);
            }
        }
        Path invalidOnly = dir.resolve("invalid-only.csv");
        DatasetCsv.write(new Dataset(java.util.Map.of(Split.TRAIN, data.train(), Split.VALIDATION, b.build(),
                Split.TEST, data.test()), java.util.Map.of()), invalidOnly);

        CliRun r = CliRun.of("calibrate", net, "--data", invalidOnly, "--out", dir.resolve("x.json"));

        assertThat(r.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(r.errLines()).containsExactly("evojoint: " + invalidOnly + ": its validation split has no valid"
                + " patterns to calibrate a dead zone on");
        assertThat(List.of(CliRun.of("calibrate", "--help").out())).allMatch(h -> h.contains("--percentile=P")
                && h.contains("--ratio=R") && h.contains("(default: 99.5)"));
    }
}
