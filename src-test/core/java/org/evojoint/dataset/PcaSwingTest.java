package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/**
 * The swing sampler about Y, analytically: with {@code t = cos(theta)} uniform, {@code w = sqrt((1 + t) / 2)} has
 * variance 1/2 - 4/9 = 1/18; {@code x} and {@code z} have variance 1/4; {@code y} is 0. So the eigenvalues are
 * 1/4, 1/4, 1/18, 0, the contributions 45, 45, 10, 0 per cent and their variance 550.
 */
class PcaSwingTest {

    private static final Pca PCA = Pca.of(DatasetGenerator.generate(Fixtures.CONE_20,
            Fixtures.swing(20000, 0, 0, 51)).train());

    @Test
    void eigenvaluesMatchTheAnalyticValues() {
        // standard errors: about 0.0017 for the 1/4 pair, 0.0004 for 1/18
        assertThat(PCA.eigenvalues()[0]).isCloseTo(0.25, within(0.01));
        assertThat(PCA.eigenvalues()[1]).isCloseTo(0.25, within(0.01));
        assertThat(PCA.eigenvalues()[2]).isCloseTo(1.0 / 18, within(0.002));
        assertThat(PCA.eigenvalues()[3]).isEqualTo(0.0);
    }

    @Test
    void contributionsAndTheirVarianceMatch() {
        assertThat(PCA.contributions()).containsExactly(new double[] {45, 45, 10, 0}, within(1.5));
        assertThat(PCA.contributionVariance()).isCloseTo(550, within(10.0));
    }

    @Test
    void zeroComponentIsTheYAxisAndThirdIsW() {
        assertThat(PCA.eigenvectors()[3]).containsExactly(new double[] {0, 0, 1, 0}, within(1e-12));
        assertThat(Math.abs(PCA.eigenvectors()[2][0])).isCloseTo(1, within(0.01));
        // the first component lies in the x-z plane, a half turn from the identity
        assertThat(Math.abs(PCA.eigenvectors()[0][0])).isLessThan(0.05);
        assertThat(PCA.firstComponentAngleDeg()).isCloseTo(
                Math.toDegrees(2 * Math.acos(Math.abs(PCA.eigenvectors()[0][0]))), within(1e-9));
    }

    @Test
    void meanIsTwoThirdsAlongW() {
        assertThat(PCA.mean()).containsExactly(new double[] {2.0 / 3, 0, 0, 0}, within(0.01));
    }
}
