package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.evojoint.report.TinyFamily.check;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.DeadZoneSpec;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.correction.BoundaryJump;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.io.Json;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The valid-poses table of a family report against a computation by hand through the other correction path
 * (NetworkCorrector, one orientation at a time, against Joint's exact correction): samples/sweeps/tiny-family.json,
 * whose runs have no zone, so that the report calibrates one per run, on the sample {@code "deadZone": {}} draws.
 */
class ValidPoseReportTest {

    @TempDir
    static Path tmp;
    static Report report;

    @BeforeAll
    static void runSweep() throws Exception {
        report = TinyFamily.runAndReport(tmp);
    }

    /** One run as computed here: share below 0.25 degree and invalid error, without and with the zone. */
    record ByHand(String joint, int validCheck, double shareWithout, double shareWith, double invalidWithout,
                  double invalidWith, double jumpNet, double jumpExact, DeadZone zone) {
    }

    static ByHand byHand(JsonNode cell) {
        Path dir = tmp.resolve(cell.get("dir").asText());
        RunConfig config = ConfigReader.read(dir.resolve("config.json"));
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());
        NetFile net = NetFile.read(dir.resolve("best-net.json"));
        assertThat(net.deadZone().active()).isFalse();
        // the sample "deadZone": {} draws in a run, not the validation split
        PatternSet sample = DeadZoneCalibration.validSample(config.joint(), config.dataset(), 2000);
        assertThat(sample.size()).isEqualTo(2000);
        assertThat(sample.invalidCount()).isZero();
        DeadZone zone = DeadZoneCalibration.of(net, sample, DeadZoneSpec.DEFAULT.percentile(),
                DeadZoneSpec.DEFAULT.ratio());
        NetFile zoned = net.withDeadZone(zone);
        // the shares on a check sample of 10,000 valid patterns of a stream of their own, the errors on the test split
        PatternSet check = DeadZoneCalibration.checkSample(config.joint(), config.dataset(), 10_000);
        assertThat(check.size()).isEqualTo(10_000);
        assertThat(check.invalidCount()).isZero();
        assertThat(check.inputs()[0][0]).isNotEqualTo(sample.inputs()[0][0]).isNotEqualTo(data.test().inputs()[0][0]);
        double[] without = figures(new NetworkCorrector(net), config.joint(), data.test());
        double[] with = figures(new NetworkCorrector(zoned), config.joint(), data.test());
        double shareWithout = figures(new NetworkCorrector(net), config.joint(), check)[0];
        double shareWith = figures(new NetworkCorrector(zoned), config.joint(), check)[0];
        BoundaryJump jump = BoundaryJump.measure(new NetworkCorrector(zoned), BoundaryJump.DEFAULT_DRAWS,
                BoundaryJump.DEFAULT_DELTA_DEG, 1);
        return new ByHand(cell.path("labels").path("joint").asText(), check.size(), shareWithout, shareWith,
                without[1], with[1], jump.maxNetDeg(), jump.maxExactDeg(), zone);
    }

    /** {share of valid patterns turned by less than 0.25 degree, mean endpoint error of the invalid ones}. */
    static double[] figures(NetworkCorrector c, Joint joint, PatternSet set) {
        double[][] in = set.inputs();
        Vec3 a = joint.limb().restDirection();
        int valid = 0, small = 0, invalid = 0;
        double error = 0;
        for (int i = 0; i < set.size(); i++) {
            Quaternion q = new Quaternion(in[0][i], in[1][i], in[2][i], in[3][i]);
            Quaternion corrected = c.correct(q);
            if (set.valid(i)) {
                valid++;
                double dot = Math.abs(corrected.w() * q.w() + corrected.x() * q.x() + corrected.y() * q.y()
                        + corrected.z() * q.z());
                if (2 * Math.acos(Math.min(1, dot)) < Math.toRadians(0.25)) {
                    small++;
                }
            } else {
                invalid++;
                Vec3 e = corrected.rotate(a), x = joint.corrected(q).rotate(a);
                error += e.minus(x).norm();
            }
        }
        return new double[] {valid == 0 ? Double.NaN : (double) small / valid,
            invalid == 0 ? Double.NaN : error / invalid};
    }

    @Test
    void eachJointsRowIsItsRunsWithoutAndWithACalibratedZone() {
        List<ByHand> runs = new ArrayList<>();
        for (JsonNode c : Json.readTree(tmp.resolve("cells.json")).get("cells")) {
            runs.add(byHand(c));
        }
        Table t = ReportBuilderTest.table(report, "valid-poses");
        assertThat(t.note()).contains("calibrated by the report as `\"deadZone\": {}` would calibrate it during the"
                + " run (the runs had none): on 2000 valid patterns drawn for it");
        List<String> joints = runs.stream().map(ByHand::joint).distinct().toList();
        assertThat(joints).hasSize(3);
        boolean someZone = false;
        for (int j = 0; j < joints.size(); j++) {
            String joint = joints.get(j);
            List<ByHand> mine = runs.stream().filter(r -> r.joint().equals(joint)).toList();
            assertThat(ReportBuilderTest.text(t, j, "joint")).isEqualTo(joint);
            assertThat(ReportBuilderTest.number(t, j, "runs")).isEqualTo(mine.size());
            assertThat(ReportBuilderTest.number(t, j, "valid check patterns")).isEqualTo(10_000 * mine.size());
            assertThat(ReportBuilderTest.number(t, j, "valid calibration patterns")).isEqualTo(2000 * mine.size());
            check(t, j, "valid < 0.25 deg, no zone (%) mean", 100 * mean(mine, ByHand::shareWithout));
            check(t, j, "valid < 0.25 deg, zone (%) mean", 100 * mean(mine, ByHand::shareWith));
            check(t, j, "valid < 0.25 deg, zone (%) min", 100 * mine.stream().mapToDouble(ByHand::shareWith).min()
                    .orElseThrow());
            check(t, j, "invalid endpoint error, no zone mean", mean(mine, ByHand::invalidWithout));
            check(t, j, "invalid endpoint error, zone mean", mean(mine, ByHand::invalidWith));
            check(t, j, "invalid error change, zone (%) max", 100 * mine.stream()
                    .mapToDouble(r -> r.invalidWith() / r.invalidWithout() - 1).max().orElseThrow());
            check(t, j, "zone start (deg) mean", mean(mine, r -> r.zone().startDeg()));
            check(t, j, "boundary jump, zone (deg) max", mine.stream().mapToDouble(ByHand::jumpNet).max()
                    .orElseThrow());
            check(t, j, "boundary jump, exact (deg) max", mine.stream().mapToDouble(ByHand::jumpExact).max()
                    .orElseThrow());
            assertThat(ReportBuilderTest.number(t, j, "runs with >= 99 % below 0.25 deg, zone"))
                    .isEqualTo(mine.stream().filter(r -> r.shareWith() >= 0.99).count());
            for (ByHand r : mine) {
                // the zone leaves at least as many valid poses alone, and the report's zone is the calibration's
                assertThat(r.shareWith()).isGreaterThanOrEqualTo(r.shareWithout());
                someZone |= r.zone().active();
            }
        }
        assertThat(someZone).isTrue();
        int all = t.rows().size() - 1;
        assertThat(ReportBuilderTest.text(t, all, "joint")).isEqualTo("mean over 3 joints");
        check(t, all, "invalid endpoint error, zone mean", joints.stream().mapToDouble(j -> mean(runs.stream()
                .filter(r -> r.joint().equals(j)).toList(), ByHand::invalidWith)).average().orElseThrow());
    }

    static double mean(List<ByHand> runs, java.util.function.ToDoubleFunction<ByHand> f) {
        return runs.stream().mapToDouble(f).average().orElseThrow();
    }
}
