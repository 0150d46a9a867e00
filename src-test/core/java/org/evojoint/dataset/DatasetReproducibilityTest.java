package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.evojoint.dataset.Fixtures.CONE_20;

import java.nio.file.Files;
import java.nio.file.Path;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A seed reproduces a dataset exactly; each split has its own random stream. */
class DatasetReproducibilityTest {

    @Test
    void sameSpecAndSeedGiveEqualDatasetsAndCsvBytes(@TempDir Path dir) throws Exception {
        for (String sample : new String[] {Samples.REGULAR, Samples.IRREGULAR}) {
            RunConfig c = ConfigReader.read(Samples.file(sample));
            Dataset a = DatasetGenerator.generate(c.joint(), c.dataset());
            Dataset b = DatasetGenerator.generate(c.joint(), c.dataset());
            Path fa = dir.resolve(sample + ".a.csv"), fb = dir.resolve(sample + ".b.csv");

            DatasetCsv.write(a, fa);
            DatasetCsv.write(b, fb);

            assertThat(a).isEqualTo(b);
            assertThat(a.totalSize()).isEqualTo(2500);
            assertThat(Files.readAllBytes(fa)).isEqualTo(Files.readAllBytes(fb));
        }
    }

    @Test
    void differentSeedsGiveDifferentData() {
        Dataset a = DatasetGenerator.generate(CONE_20, Fixtures.swing(200, 100, 100, 1));
        Dataset b = DatasetGenerator.generate(CONE_20, Fixtures.swing(200, 100, 100, 2));

        for (Split s : Split.values()) {
            assertThat(a.split(s)).as(s.label()).isNotEqualTo(b.split(s));
            assertThat(a.split(s).input(0)).as(s.label()).isNotEqualTo(b.split(s).input(0));
        }
    }

    @Test
    void splitsDrawFromDifferentStreams() {
        Dataset d = DatasetGenerator.generate(CONE_20, Fixtures.swing(100, 100, 100, 7));

        assertThat(d.train().input(0)).isNotEqualTo(d.validation().input(0));
        assertThat(d.validation().input(0)).isNotEqualTo(d.test().input(0));
    }

    @Test
    void changingTheTestSizeLeavesTrainAndValidationUnchanged() {
        Dataset big = DatasetGenerator.generate(CONE_20, Fixtures.swing(300, 150, 1000, 11));
        Dataset small = DatasetGenerator.generate(CONE_20, Fixtures.swing(300, 150, 10, 11));

        assertThat(small.train()).isEqualTo(big.train());
        assertThat(small.validation()).isEqualTo(big.validation());
        for (int i = 0; i < 10; i++) {
            assertThat(small.test().input(i)).isEqualTo(big.test().input(i)); // same stream, shorter
        }
    }

    @Test
    void changingTheTrainSizeLeavesTheOtherSplitsUnchanged() {
        Dataset a = DatasetGenerator.generate(CONE_20, Fixtures.swing(50, 120, 80, 3));
        Dataset b = DatasetGenerator.generate(CONE_20, Fixtures.swing(900, 120, 80, 3));

        assertThat(b.validation()).isEqualTo(a.validation());
        assertThat(b.test()).isEqualTo(a.test());
    }

    @Test
    void balancedSplitsAreAlsoIndependentOfEachOthersSizes() {
        Dataset a = DatasetGenerator.generate(CONE_20, Fixtures.balanced(200, 100, 40, 0.5, 5));
        Dataset b = DatasetGenerator.generate(CONE_20, Fixtures.balanced(200, 100, 400, 0.5, 5));

        assertThat(b.train()).isEqualTo(a.train());
        assertThat(b.validation()).isEqualTo(a.validation());
    }
}
