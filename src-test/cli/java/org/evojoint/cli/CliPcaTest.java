package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.io.Json;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code evojoint pca FILE}: the PCA of a dataset file, of all patterns or of one split. */
class CliPcaTest {

    @TempDir
    static Path dir;

    static Path csv;

    @BeforeAll
    static void writeDataset() {
        csv = dir.resolve("regular.csv");
        CliRun r = CliRun.of("dataset", CliRun.sample(CliRun.REGULAR), "--out", csv);
        assertThat(r.exitCode()).as(r.err()).isZero();
    }

    @Test
    void printsFourComponents() {
        CliRun r = CliRun.of("pca", csv);

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OK);
        assertThat(r.err()).isEmpty();
        assertThat(r.out()).startsWith("PCA of the inputs of " + csv + " (2500 patterns)")
                .containsPattern("(?m)^  1\\s+\\S+\\s+[0-9.]+%\\s+\\([-+]")
                .containsPattern("(?m)^  2\\s")
                .containsPattern("(?m)^  3\\s")
                // swing about Y: the last component is the Y axis with eigenvalue exactly 0
                .containsPattern("(?m)^  4\\s+0\\.00000\\s+0\\.000%\\s+"
                        + "\\(\\+0\\.000000, \\+0\\.000000, \\+1\\.000000, \\+0\\.000000\\)$")
                .doesNotContain("-0.000000")
                .doesNotContainPattern("(?m)^  5\\s")
                .contains("variance of the contributions: ", "rotation between the first component and the identity: ")
                // swing about Y: the last component, the Y axis, is half a turn from the identity
                .containsPattern("(?m)^  population variance of the contributions: [0-9.]+$")
                .containsPattern("(?m)^  rotation between each component and the identity: "
                        + "[0-9.]+, [0-9.]+, [0-9.]+, 180\\.0000 deg$");
    }

    @Test
    void jsonMatchesThePcaOfTheFile() throws Exception {
        CliRun r = CliRun.of("pca", csv, "--json");
        Pca expected = Pca.of(DatasetCsv.read(csv).all());

        JsonNode j = Json.parse(r.out());

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OK);
        assertThat(j.get("patterns").asInt()).isEqualTo(2500);
        for (int i = 0; i < 4; i++) {
            JsonNode c = j.get("components").get(i);
            assertThat(c.get("eigenvalue").asDouble()).isEqualTo(expected.eigenvalues()[i]);
            assertThat(c.get("contributionPercent").asDouble()).isEqualTo(expected.contributions()[i]);
            assertThat(c.get("angleToIdentityDeg").asDouble()).isEqualTo(expected.angleToIdentityDeg(i));
            for (int k = 0; k < 4; k++) {
                assertThat(c.get("eigenvector").get(k).asDouble()).isEqualTo(expected.eigenvectors()[i][k]);
            }
        }
        assertThat(j.get("contributionVariance").asDouble()).isEqualTo(expected.contributionVariance());
        assertThat(j.get("contributionPopulationVariance").asDouble())
                .isEqualTo(expected.contributionPopulationVariance());
        assertThat(j.get("firstComponentAngleDeg").asDouble()).isEqualTo(expected.firstComponentAngleDeg());
    }

    @Test
    void splitOptionSelectsOneSplit() throws Exception {
        CliRun train = CliRun.of("pca", csv, "--split", "train");
        CliRun validation = CliRun.of("pca", csv, "--split", "validation", "--json");

        assertThat(train.exitCode()).isEqualTo(ExitCodes.OK);
        assertThat(train.out()).startsWith("PCA of the train inputs of " + csv + " (1000 patterns)");
        assertThat(Json.parse(validation.out()).get("patterns").asInt()).isEqualTo(500);
        assertThat(CliRun.of("pca", csv, "--split", "all").out()).contains("(2500 patterns)");
    }

    @Test
    void unknownSplitIsAUsageError() {
        CliRun r = CliRun.of("pca", csv, "--split", "bogus");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.USAGE).isEqualTo(2);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).startsWith("evojoint").contains("--split", "bogus");
        assertThat(r.out()).isEmpty();
    }

    @Test
    void uncentredConventionIsTheSecondMomentPca() throws Exception {
        CliRun text = CliRun.of("pca", csv, "--convention", "uncentred", "--split", "train");
        CliRun json = CliRun.of("pca", csv, "--convention", "uncentred", "--json");
        Pca expected = Pca.of(DatasetCsv.read(csv).all(), PcaConvention.UNCENTRED);

        assertThat(text.exitCode()).as(text.err()).isEqualTo(ExitCodes.OK);
        assertThat(text.out()).startsWith("Uncentred PCA of the train inputs of " + csv + " (1000 patterns)");
        JsonNode j = Json.parse(json.out());
        assertThat(j.get("convention").asText()).isEqualTo("uncentred");
        assertThat(j.get("contributionPopulationVariance").asDouble())
                .isEqualTo(expected.contributionPopulationVariance());
        assertThat(j.get("components").get(0).get("eigenvalue").asDouble()).isEqualTo(expected.eigenvalues()[0]);
        assertThat(Json.parse(CliRun.of("pca", csv, "--json").out()).get("convention").asText())
                .isEqualTo("centred");
    }

    @Test
    void unknownConventionIsAUsageError() {
        CliRun r = CliRun.of("pca", csv, "--convention", "centered");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).contains("--convention", "centred or uncentred", "'centered'");
        assertThat(r.out()).isEmpty();
    }
}
