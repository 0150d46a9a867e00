package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.evojoint.report.TinyFamily.check;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Steepness;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The steep table of a family report against a computation by hand through the other correction path
 * (NetworkCorrector, one orientation at a time, against the exact correction) on samples/sweeps/tiny-family.json:
 * a joint's row pools its runs' patterns, a group's row is the mean of its joints' rows, and the group of all joints
 * gives the family table's mean endpoint error.
 */
class SteepErrorReportTest {

    @TempDir
    static Path tmp;
    static Report report;

    @BeforeAll
    static void runSweep() throws Exception {
        report = TinyFamily.runAndReport(tmp);
    }

    /** One run by hand: its joint, patterns, steep patterns and the summed endpoint errors of each kind. */
    record ByHand(String joint, int patterns, int steep, double errorSteep, double errorRest) {
    }

    static ByHand byHand(JsonNode cell) {
        Path dir = tmp.resolve(cell.get("dir").asText());
        RunConfig config = ConfigReader.read(dir.resolve("config.json"));
        PatternSet test = DatasetGenerator.generate(config.joint(), config.dataset()).test();
        NetworkCorrector c = new NetworkCorrector(NetFile.read(dir.resolve("best-net.json")));
        int steep = 0;
        double es = 0, er = 0;
        for (int i = 0; i < test.size(); i++) {
            Quaternion q = test.input(i);
            double e = c.compare(q).endpointDistance();
            if (Steepness.steep(config.joint().constraint(), q.rotate(config.limbAxis()),
                    Math.toRadians(Steepness.DEFAULT_DELTA_DEG))) {
                steep++;
                es += e;
            } else {
                er += e;
            }
        }
        return new ByHand(cell.path("labels").path("joint").asText(), test.size(), steep, es, er);
    }

    @Test
    void eachRowPoolsItsRunsAndEachGroupAveragesItsJoints() {
        List<ByHand> runs = new ArrayList<>();
        for (JsonNode c : Json.readTree(tmp.resolve("cells.json")).get("cells")) {
            runs.add(byHand(c));
        }
        Table t = ReportBuilderTest.table(report, "steep");
        List<String> joints = runs.stream().map(ByHand::joint).distinct().toList();
        assertThat(joints).hasSize(3);
        double[] all = new double[joints.size()];
        for (int j = 0; j < joints.size(); j++) {
            String joint = joints.get(j);
            List<ByHand> mine = runs.stream().filter(r -> r.joint().equals(joint)).toList();
            int n = mine.stream().mapToInt(ByHand::patterns).sum(), s = mine.stream().mapToInt(ByHand::steep).sum();
            double es = mine.stream().mapToDouble(ByHand::errorSteep).sum();
            double er = mine.stream().mapToDouble(ByHand::errorRest).sum();
            assertThat(ReportBuilderTest.text(t, j, "joint")).isEqualTo(joint);
            assertThat(ReportBuilderTest.number(t, j, "runs")).isEqualTo(mine.size());
            assertThat(ReportBuilderTest.number(t, j, "test patterns")).isEqualTo(n);
            check(t, j, "steep patterns (%)", 100.0 * s / n);
            check(t, j, "endpoint error, the others", er / (n - s));
            check(t, j, "share of the error on steep patterns (%)", 100 * es / (es + er));
            check(t, j, "endpoint error, all", (es + er) / n);
            if (s > 0) {
                check(t, j, "endpoint error, steep", es / s);
            } else {
                assertThat(ReportBuilderTest.text(t, j, "endpoint error, steep")).isEmpty();
            }
            all[j] = (es + er) / n;
        }
        // the last row, the group of all joints, is the mean of the joints' rows: the family table's mean
        int last = t.rows().size() - 1;
        assertThat(ReportBuilderTest.text(t, last, "kind")).isEqualTo("all");
        check(t, last, "endpoint error, all", (all[0] + all[1] + all[2]) / 3);
        Table family = ReportBuilderTest.table(report, "family");
        int allJoints = -1;
        for (int r = 0; r < family.rows().size(); r++) {
            allJoints = ReportBuilderTest.text(family, r, "kind").equals("all") ? r : allJoints;
        }
        assertThat(ReportBuilderTest.number(t, last, "endpoint error, all"))
                .isCloseTo(ReportBuilderTest.number(family, allJoints, "endpoint error mean"), within(1e-4));
    }
}
