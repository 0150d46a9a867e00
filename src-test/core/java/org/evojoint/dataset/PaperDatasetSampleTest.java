package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;

/**
 * samples/datasets/paper-cone-120.json: the paper sampler at a 120-degree radius, the figures that
 * docs/paper-datasets.md quotes for it.
 */
class PaperDatasetSampleTest {

    @Test
    void sampleHasAQuarterOnTheOtherSideAndTheRadiusDependentPca() {
        RunConfig c = ConfigReader.read(Samples.file("datasets/paper-cone-120.json"));
        assertThat(c.dataset().sampler()).isEqualTo(new SamplerSpec.Paper(2));
        PatternSet train = DatasetGenerator.generate(c.joint(), c.dataset()).train();

        // swings uniform on [0, 240] degrees: w < 0 past 180 (a quarter), valid up to 120 (a half)
        int valid = 0;
        for (int i = 0; i < train.size(); i++) {
            valid += train.valid(i) ? 1 : 0;
        }
        assertThat(Fixtures.negativeW(train) / 1000.0).isCloseTo(0.25, within(0.07));
        assertThat(valid / 1000.0).isCloseTo(0.5, within(0.08));
        // expected 223.3; 200 seeds gave a standard deviation of 5.4
        assertThat(Pca.of(train, PcaConvention.UNCENTRED).contributionPopulationVariance())
                .isCloseTo(PaperSamplerProperties.expectedUncentredVariance(120), within(25.0));
        assertThat(PaperSamplerProperties.expectedUncentredVariance(120)).isCloseTo(223.3, within(0.1));
    }
}
