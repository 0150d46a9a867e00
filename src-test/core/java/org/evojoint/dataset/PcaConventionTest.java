package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** The two matrices a {@link Pca} can decompose, on data small enough to work out by hand. */
class PcaConventionTest {

    /** The inputs (1, 0, 0, 0) and (0, 1, 0, 0), component-major. */
    private static final double[][] TWO = {{1, 0}, {0, 1}, {0, 0}, {0, 0}};

    @Test
    void uncentredIsTheSecondMomentAboutTheOrigin() {
        // (1/2) (e_w e_w^T + e_x e_x^T) = diag(1/2, 1/2, 0, 0)
        Pca pca = Pca.of(TWO, 2, PcaConvention.UNCENTRED);
        assertThat(pca.convention()).isEqualTo(PcaConvention.UNCENTRED);
        assertThat(pca.eigenvalues()).containsExactly(new double[] {0.5, 0.5, 0, 0}, within(1e-15));
        assertThat(pca.contributions()).containsExactly(new double[] {50, 50, 0, 0}, within(1e-12));
        // percentages 50, 50, 0, 0 about their mean 25: squares 625 each, over 3 and over 4
        assertThat(pca.contributionVariance()).isCloseTo(2500.0 / 3, within(1e-9));
        assertThat(pca.contributionPopulationVariance()).isCloseTo(625, within(1e-9));
        assertThat(pca.mean()).containsExactly(new double[] {0.5, 0.5, 0, 0}, within(1e-15));
    }

    @Test
    void centredIsTheSampleCovariance() {
        // about the mean (1/2, 1/2, 0, 0), divisor n - 1 = 1: [[1/2, -1/2], [-1/2, 1/2]], eigenvalues 1 and 0
        Pca pca = Pca.of(TWO, 2, PcaConvention.CENTRED);
        assertThat(pca.convention()).isEqualTo(PcaConvention.CENTRED);
        assertThat(pca.eigenvalues()).containsExactly(new double[] {1, 0, 0, 0}, within(1e-15));
        double r = Math.sqrt(0.5);
        assertThat(pca.eigenvectors()[0]).containsExactly(new double[] {r, -r, 0, 0}, within(1e-12));
        assertThat(Pca.of(TWO, 2).eigenvalues()).containsExactly(pca.eigenvalues());
    }

    @Test
    void uncentredCannotTellAQuaternionFromItsNegation() {
        double[][] mixed = {{0.9, -0.3, 0.5}, {0.1, 0.9, -0.5}, {0.4, -0.3, 0.5}, {0.1, 0.1, 0.5}};
        double[][] flipped = {{-0.9, -0.3, -0.5}, {-0.1, 0.9, 0.5}, {-0.4, -0.3, -0.5}, {-0.1, 0.1, -0.5}};
        assertThat(Pca.of(flipped, 3, PcaConvention.UNCENTRED).eigenvalues())
                .containsExactly(Pca.of(mixed, 3, PcaConvention.UNCENTRED).eigenvalues(), within(1e-15));
        assertThat(Pca.of(flipped, 3, PcaConvention.CENTRED).eigenvalues()[0])
                .isNotCloseTo(Pca.of(mixed, 3, PcaConvention.CENTRED).eigenvalues()[0], within(1e-3));
    }

    @Test
    void labelsAreTheConfigurationNames() {
        assertThat(PcaConvention.labels()).containsExactly("centred", "uncentred");
        assertThat(PcaConvention.fromLabel("uncentred")).isEqualTo(PcaConvention.UNCENTRED);
        assertThat(PcaConvention.fromLabel("centered")).isNull();
        assertThatThrownBy(() -> Pca.of(TWO, 2, null)).isInstanceOf(NullPointerException.class);
    }
}
