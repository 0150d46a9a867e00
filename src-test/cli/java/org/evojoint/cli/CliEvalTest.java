package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.correction.SteepPatterns;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.network.QueryEvaluator;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** {@code evojoint eval NET --data FILE}: the metrics of a real trained net, and its raw outputs. */
class CliEvalTest {

    @TempDir
    static Path dir;

    static TrainedNets.Fixture correction, corrected, endpoint;

    @BeforeAll
    static void trainNets() {
        correction = TrainedNets.write(dir, TargetKind.CORRECTION);
        corrected = TrainedNets.write(dir, TargetKind.CORRECTED);
        endpoint = TrainedNets.write(dir, TargetKind.ENDPOINT);
    }

    private static TrainedNets.Fixture fixture(TargetKind kind) {
        return kind == TargetKind.CORRECTION ? correction : kind == TargetKind.CORRECTED ? corrected : endpoint;
    }

    /** What eval must report, computed here straight from the library. */
    private static ErrorReport expected(TrainedNets.Fixture f, Split s, double thresholdDeg) {
        NetFile net = NetFile.read(f.net());
        PatternSet set = DatasetCsv.read(f.csv()).split(s);
        double[][] out = net.network().forward(set.inputs(), set.size());
        return Metrics.evaluate(set, out, net.target(), net.limbAxis(), thresholdDeg);
    }

    /**
     * A split's metrics without the keys added for valid poses (CliValidPosesTest checks those): the keys before
     * them, unchanged.
     */
    static JsonNode existing(JsonNode split) {
        com.fasterxml.jackson.databind.node.ObjectNode o = split.deepCopy();
        assertThat(o.remove(List.of("invalidPatterns", "validPatterns", "steepPatterns", "otherPatterns",
                "validTurns"))).isNotNull();
        return o;
    }

    @ParameterizedTest
    @EnumSource(TargetKind.class)
    void jsonIsMetricsEvaluateOfEverySplit(TargetKind kind) throws Exception {
        TrainedNets.Fixture f = fixture(kind);
        CliRun r = CliRun.of("eval", f.net(), "--data", f.csv(), "--json");

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).isEmpty();
        JsonNode j = Json.parse(r.out());
        assertThat(j.size()).isEqualTo(3);
        for (Split s : Split.values()) {
            ErrorReport e = expected(f, s, Metrics.DEFAULT_THRESHOLD_DEG);
            JsonNode m = j.get(s.label());

            assertThat(Json.write(existing(m))).isEqualTo(Json.write(ErrorReportJson.of(e))); // exact doubles
            assertThat(m.get("patterns").asInt()).isEqualTo(f.data().split(s).size());
            // the steep patterns and the others part the split: their errors add up to its own
            JsonNode steep = m.get("steepPatterns"), others = m.get("otherPatterns");
            boolean[] mask = SteepPatterns.of(f.file().joint(), f.data().split(s));
            int ns = 0;
            for (boolean b : mask) {
                ns += b ? 1 : 0;
            }
            assertThat(steep.get("patterns").asInt()).isEqualTo(ns);
            assertThat(others.get("patterns").asInt()).isEqualTo(mask.length - ns);
            double sum = (ns == 0 ? 0 : ns * steep.get("meanPythagorean").asDouble())
                    + (mask.length - ns) * others.get("meanPythagorean").asDouble();
            assertThat(sum / mask.length).isCloseTo(e.meanPythagorean(), within(1e-12));
            assertThat(m.get("sse").asDouble()).isEqualTo(e.sse());
            assertThat(m.get("meanAngularDeg").asDouble()).isEqualTo(e.meanAngularDeg());
            assertThat(m.get("meanPythagoreanRaw").asDouble()).isEqualTo(e.meanPythagoreanRaw());
            assertThat(m.get("meanDistance4d").asDouble()).isEqualTo(e.meanDistance4d()).isPositive();
            assertThat(m.get("maxDistance4dRaw").asDouble()).isEqualTo(e.maxDistance4dRaw());
            assertThat(m.get("confusion").get("truePositive").asLong()).isEqualTo(e.confusion().truePositive());
        }
    }

    @Test
    void tableShowsEverySplitWithTheSameNumbers() {
        CliRun r = CliRun.of("eval", correction.net(), "--data", correction.csv());

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("evaluation of " + correction.net() + " on " + correction.csv())
                .contains("target correction", "radius 20.0 deg", "SSE", "MSE", "mean pyth", "max ang deg",
                        "TP", "FP", "TN", "FN", "accuracy", "more than 1 deg")
                .doesNotContain("wrote");
        List<String> lines = r.out().lines().toList();
        for (Split s : Split.values()) {
            ErrorReport e = expected(correction, s, 1);
            String errors = String.format(Locale.ROOT, "  %-10s %9d %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g",
                    s.label(), e.patterns(), e.sse(), e.mse(), e.meanPythagorean(), e.maxPythagorean(),
                    e.meanAngularDeg(), e.maxAngularDeg());
            String confusion = String.format(Locale.ROOT, "  %-10s %9d %9d %9d %9d %8.2f%%", s.label(),
                    e.confusion().truePositive(), e.confusion().falsePositive(), e.confusion().trueNegative(),
                    e.confusion().falseNegative(), 100 * e.confusion().accuracy());

            String bothWays = String.format(Locale.ROOT,
                    "  %-10s %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g", s.label(),
                    e.meanPythagorean(), e.maxPythagorean(), e.meanPythagoreanRaw(), e.maxPythagoreanRaw(),
                    e.meanDistance4d(), e.maxDistance4d(), e.meanDistance4dRaw(), e.maxDistance4dRaw());

            assertThat(lines).contains(errors, confusion, bothWays);
        }
        assertThat(r.out()).contains("mean pyth raw", "mean 4d", "max 4d raw", "by steepness: patterns where the exact"
                + " correction is steep or jumps");
    }

    @Test
    void thresholdChangesTheClassification() throws Exception {
        CliRun r = CliRun.of("eval", correction.net(), "--data", correction.csv(), "--json", "--threshold", "45");

        JsonNode test = Json.parse(r.out()).get("test");

        assertThat(Json.write(existing(test)))
                .isEqualTo(Json.write(ErrorReportJson.of(expected(correction, Split.TEST, 45))));
        assertThat(test.get("thresholdDeg").asDouble()).isEqualTo(45);
        assertThat(CliRun.of("eval", correction.net(), "--data", correction.csv(), "--threshold", "0.5").out())
                .contains("more than 0.5 deg");
    }

    @Test
    void emptySplitsAreLeftOut() throws Exception {
        TrainedNets.Fixture f = TrainedNets.write(dir, TargetKind.CORRECTION, 0);

        CliRun json = CliRun.of("eval", f.net(), "--data", f.csv(), "--json");
        CliRun text = CliRun.of("eval", f.net(), "--data", f.csv());

        assertThat(json.exitCode()).as(json.err()).isZero();
        JsonNode j = Json.parse(json.out());
        assertThat(j.has("validation")).isFalse();
        assertThat(j.has("train")).isTrue();
        assertThat(j.has("test")).isTrue();
        assertThat(text.out()).doesNotContain("validation").contains("  train ", "  test ");
    }

    @Test
    void outputsFileHasOneRowPerPatternWithBitExactRawOutputs() throws Exception {
        Path out = dir.resolve("outputs.csv");
        CliRun r = CliRun.of("eval", corrected.net(), "--data", corrected.csv(), "--out", out);

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).endsWith("wrote " + out + System.lineSeparator());
        List<String> rows = Files.readAllLines(out);
        assertThat(rows.get(0)).isEqualTo("split,in_w,in_x,in_y,in_z,net_w,net_x,net_y,net_z");
        assertThat(rows).hasSize(1 + TrainedNets.TRAIN + TrainedNets.VALIDATION + TrainedNets.TEST);
        QueryEvaluator q = corrected.file().network().newQuery();
        int row = 1;
        for (Split s : Split.values()) {
            PatternSet set = corrected.data().split(s);
            double[][] batch = corrected.file().network().forward(set.inputs(), set.size());
            for (int i = 0; i < set.size(); i++, row++) {
                String[] f = rows.get(row).split(",");
                assertThat(f).hasSize(9);
                assertThat(f[0]).isEqualTo(s.label());
                double[] in = set.input(i).toArray(), single = new double[4];
                q.evaluate(in, 0, single, 0);
                for (int c = 0; c < 4; c++) {
                    assertThat(Double.parseDouble(f[1 + c])).isEqualTo(in[c]);
                    assertThat(Double.parseDouble(f[5 + c])).as("row %d, output %d", row, c)
                            .isEqualTo(batch[c][i]).isEqualTo(single[c]);
                }
            }
        }
    }

    @Test
    void outputsFollowTheDatasetFileOrder() throws Exception {
        List<String> lines = Files.readAllLines(correction.csv());
        // the test rows first, then the rest: interleaved splits must come out in this order
        List<String> reordered = new java.util.ArrayList<>(List.of(lines.get(0)));
        lines.stream().skip(1).filter(l -> l.startsWith("test,")).forEach(reordered::add);
        lines.stream().skip(1).filter(l -> !l.startsWith("test,")).forEach(reordered::add);
        Path csv = Files.write(dir.resolve("reordered.csv"), reordered);
        Path out = dir.resolve("reordered-out.csv");

        CliRun r = CliRun.of("eval", correction.net(), "--data", csv, "--out", out);

        assertThat(r.exitCode()).as(r.err()).isZero();
        List<String> rows = Files.readAllLines(out);
        assertThat(rows).hasSize(reordered.size());
        for (int i = 1; i < rows.size(); i++) {
            String[] in = reordered.get(i).split(","), got = rows.get(i).split(",");
            assertThat(List.of(got).subList(0, 5)).isEqualTo(List.of(in).subList(0, 5));
        }
    }

    @Test
    void helpListsArgumentsAndOptions() {
        for (Object[] args : new Object[][] {{"eval", "--help"}, {"help", "eval"}}) {
            CliRun r = CliRun.of(args);

            assertThat(r.exitCode()).isZero();
            assertThat(r.out()).contains("Usage: evojoint eval", "NET.json", "--data=FILE.csv", "--out=OUT.csv",
                    "--force", "--threshold=DEG", "(default: 1.0)", "--json");
        }
    }

    @Test
    void existingOutputNeedsForce() throws Exception {
        Path out = Files.writeString(dir.resolve("exists.csv"), "keep me\n");

        CliRun refused = CliRun.of("eval", correction.net(), "--data", correction.csv(), "--out", out);

        assertThat(refused.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
        assertThat(refused.errLines()).containsExactly("evojoint: " + out + " already exists; pass --force to replace it");
        assertThat(refused.out()).isEmpty();
        assertThat(Files.readString(out)).isEqualTo("keep me\n");

        CliRun forced = CliRun.of("eval", correction.net(), "--data", correction.csv(), "--out", out, "--force");

        assertThat(forced.exitCode()).as(forced.err()).isZero();
        assertThat(Files.readAllLines(out).get(0)).isEqualTo(NetOutputsCsv.HEADER);
    }
}
