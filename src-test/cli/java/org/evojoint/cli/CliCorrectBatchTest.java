package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.correction.BatchCorrection;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code evojoint correct NET --in FILE.csv --out OUT.csv}: a file of orientations, each as one correction. */
class CliCorrectBatchTest {

    @TempDir
    static Path dir;

    static TrainedNets.Fixture fixture;
    /** The test split's inputs as a track: a frame column, then z, w, x, y (columns found by name). */
    static Path track;
    static PatternSet test;

    @BeforeAll
    static void write() throws Exception {
        fixture = TrainedNets.write(dir, TargetKind.CORRECTION);
        test = fixture.data().test();
        StringBuilder sb = new StringBuilder("frame,z,w,x,y\n");
        double[][] in = test.inputs();
        for (int p = 0; p < test.size(); p++) {
            sb.append(p).append(',').append(in[3][p]).append(',').append(in[0][p]).append(',').append(in[1][p])
                    .append(',').append(in[2][p]).append('\n');
        }
        track = CliRun.write(dir, "track.csv", sb.toString());
    }

    private static Quaternion input(int p) {
        double[][] in = test.inputs();
        return new Quaternion(in[0][p], in[1][p], in[2][p], in[3][p]);
    }

    private static Quaternion quaternion(String[] f, int at) {
        return new Quaternion(Double.parseDouble(f[at]), Double.parseDouble(f[at + 1]), Double.parseDouble(f[at + 2]),
                Double.parseDouble(f[at + 3]));
    }

    @Test
    void everyRowIsTheSingleCorrectionOfItsOrientation() throws Exception {
        Path out = dir.resolve("rows.csv");

        CliRun r = CliRun.of("correct", fixture.net(), "--in", track, "--out", out);

        assertThat(r.exitCode()).as(r.err()).isZero();
        List<String> lines = Files.readAllLines(out);
        assertThat(lines.get(0)).isEqualTo("frame,z,w,x,y," + BatchCorrection.ADDED);
        assertThat(lines).hasSize(1 + test.size());
        NetFile nf = NetFile.read(fixture.net());
        List<String> inputRows = Files.readAllLines(track);
        int invalid = 0;
        for (int p = 0; p < test.size(); p++) {
            String line = lines.get(1 + p);
            assertThat(line).startsWith(inputRows.get(1 + p) + ",");
            String[] f = line.split(",");
            CorrectionComparison c = new NetworkCorrector(nf).compare(input(p).normalize()); // as the single command
            assertThat(quaternion(f, 5)).isEqualTo(c.netCorrected());
            assertThat(quaternion(f, 9)).isEqualTo(c.exact().corrected());
            assertThat(Double.parseDouble(f[13])).isEqualTo(c.angleDeg());
            assertThat(Double.parseDouble(f[14])).isEqualTo(c.endpointDistance());
            assertThat(f[15]).isEqualTo(test.valid(p) ? "1" : "0");
            assertThat(f[16]).isEqualTo(c.networkInvalid() ? "1" : "0");
            invalid += test.valid(p) ? 0 : 1;
        }
        assertThat(invalid).isPositive();
        assertThat(r.out()).contains("corrected " + test.size() + " orientations of " + track, invalid + " invalid",
                "wrote " + out);
    }

    @Test
    void jsonSummaryAgreesWithTheRows() throws Exception {
        Path out = dir.resolve("summary.csv");

        CliRun r = CliRun.of("correct", fixture.net(), "--in", track, "--out", out, "--json");

        assertThat(r.exitCode()).as(r.err()).isZero();
        JsonNode s = Json.parse(r.out());
        List<String> rows = Files.readAllLines(out).subList(1, 1 + test.size());
        double angles = 0, max = 0;
        int invalid = 0, misclassified = 0;
        for (String row : rows) {
            String[] f = row.split(",");
            double a = Double.parseDouble(f[13]);
            angles += a;
            max = Math.max(max, a);
            invalid += f[15].equals("0") ? 1 : 0;
            misclassified += f[15].equals(f[16]) ? 1 : 0; // valid 1 with net_invalid 1, or valid 0 with 0
        }
        assertThat(s.get("rows").asInt()).isEqualTo(test.size());
        assertThat(s.get("invalid").asInt()).isEqualTo(invalid);
        assertThat(s.get("scaled").asInt()).isZero();
        assertThat(s.get("meanAngleDeg").asDouble()).isCloseTo(angles / rows.size(),
                org.assertj.core.api.Assertions.within(1e-12));
        assertThat(s.get("maxAngleDeg").asDouble()).isEqualTo(max);
        assertThat(s.get("misclassified").asInt()).isEqualTo(misclassified);
    }

    @Test
    void anExistingOutputIsKeptWithoutForce() throws Exception {
        Path out = CliRun.write(dir, "kept.csv", "precious\n");

        CliRun refused = CliRun.of("correct", fixture.net(), "--in", track, "--out", out);

        assertThat(refused.exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
        assertThat(refused.err()).isEqualTo("evojoint: " + out + " already exists; pass --force to replace it\n");
        assertThat(Files.readString(out)).isEqualTo("precious\n");
        assertThat(CliRun.of("correct", fixture.net(), "--in", track, "--out", out, "--force").exitCode()).isZero();
        assertThat(Files.readAllLines(out)).hasSize(1 + test.size());
    }

    @Test
    void badInputIsOneLineAndWritesNothing() throws Exception {
        Path out = dir.resolve("never.csv");
        Path offUnit = CliRun.write(dir, "off.csv", "w,x,y,z\n1,0,0,0\n2,0,0,0\n");
        Path again = CliRun.write(dir, "again.csv", "w,x,y,z,net_w\n1,0,0,0,1\n");

        CliRun r1 = CliRun.of("correct", fixture.net(), "--in", offUnit, "--out", out);
        Path againOut = dir.resolve("again-out.csv");
        CliRun r2 = CliRun.of("correct", fixture.net(), "--in", again, "--out", againOut);
        CliRun r3 = CliRun.of("correct", fixture.net(), "--in", dir.resolve("absent.csv"), "--out", out);
        CliRun r4 = CliRun.of("correct", fixture.net(), "--in", track);
        CliRun r5 = CliRun.of("correct", fixture.net(), 1, 0, 0, 0, "--in", track, "--out", out);
        CliRun r6 = CliRun.of("correct", fixture.net(), 1, 0, 0);

        assertThat(r1.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(r1.err()).isEqualTo("evojoint: " + offUnit + ": line 3: the quaternion is not of unit length (norm"
                + " 2.0); pass --normalize to normalise it\n");
        // a column named as an added one no longer refuses the file: the added columns are prefixed
        assertThat(r2.exitCode()).as(r2.err()).isZero();
        assertThat(Files.readAllLines(againOut).get(0)).isEqualTo("w,x,y,z,net_w,correct_"
                + BatchCorrection.ADDED.replace(",", ",correct_"));
        assertThat(r2.out()).contains("the added columns are prefixed");
        assertThat(r3.err()).isEqualTo("evojoint: " + dir.resolve("absent.csv") + ": no such file\n");
        assertThat(r4.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(r4.err()).contains("--in needs --out");
        assertThat(r5.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(r5.err()).contains("either W X Y Z or --in");
        assertThat(r6.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(r6.err()).contains("expected the four components W X Y Z", "got 3");
        assertThat(out).doesNotExist();

        CliRun scaled = CliRun.of("correct", fixture.net(), "--in", offUnit, "--out", out, "--normalize", "--json");
        assertThat(scaled.exitCode()).as(scaled.err()).isZero();
        assertThat(Json.parse(scaled.out()).get("scaled").asInt()).isEqualTo(1);
        // the scaled row is corrected as the unit quaternion it stands for
        assertThat(Files.readAllLines(out).get(2)).startsWith("2,0,0,0,")
                .isEqualTo(Files.readAllLines(out).get(1).replaceFirst("^1,", "2,"));
    }
}
