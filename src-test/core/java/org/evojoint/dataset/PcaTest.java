package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;

import org.evojoint.testing.Jacobi;
import org.junit.jupiter.api.RepeatedTest;
import org.junit.jupiter.api.RepetitionInfo;
import org.junit.jupiter.api.Test;

/** The PCA against an independent eigen-solver, and its derived numbers against their definitions. */
class PcaTest {

    /** {@code n} correlated 4-vectors {@code m + A g} with Gaussian {@code g}. */
    private static double[][] correlated(long seed, int n) {
        Random r = new Random(seed);
        double[][] a = new double[4][4];
        double[] m = new double[4];
        for (int i = 0; i < 4; i++) {
            m[i] = r.nextGaussian();
            for (int j = 0; j < 4; j++) {
                a[i][j] = r.nextGaussian();
            }
        }
        double[][] data = new double[4][n];
        double[] g = new double[4];
        for (int k = 0; k < n; k++) {
            for (int j = 0; j < 4; j++) {
                g[j] = r.nextGaussian();
            }
            for (int i = 0; i < 4; i++) {
                double s = m[i];
                for (int j = 0; j < 4; j++) {
                    s += a[i][j] * g[j];
                }
                data[i][k] = s;
            }
        }
        return data;
    }

    @RepeatedTest(5)
    void agreesWithAJacobiEigenDecomposition(RepetitionInfo rep) {
        double[][] data = correlated(100 + rep.getCurrentRepetition(), 500);
        Jacobi.Eigen ref = Jacobi.of(Jacobi.covariance(data, 500));

        Pca pca = Pca.of(data, 500);

        assertThat(pca.patterns()).isEqualTo(500);
        for (int r = 0; r < 4; r++) {
            assertThat(pca.eigenvalues()[r]).isCloseTo(ref.values()[r], within(1e-10 * ref.values()[0]));
            double dot = 0;
            for (int c = 0; c < 4; c++) {
                dot += pca.eigenvectors()[r][c] * ref.vectors()[r][c];
            }
            assertThat(Math.abs(dot)).as("component %d", r).isCloseTo(1, within(1e-8));
        }
    }

    @RepeatedTest(5)
    void meanIsTheSampleMean(RepetitionInfo rep) {
        double[][] data = correlated(200 + rep.getCurrentRepetition(), 300);

        Pca pca = Pca.of(data, 300);

        for (int c = 0; c < 4; c++) {
            double s = 0;
            for (int i = 0; i < 300; i++) {
                s += data[c][i];
            }
            assertThat(pca.mean()[c]).isCloseTo(s / 300, within(1e-12));
        }
    }

    @RepeatedTest(5)
    void structureHoldsOnRandomData(RepetitionInfo rep) {
        Pca pca = Pca.of(correlated(300 + rep.getCurrentRepetition(), 400), 400);
        double[] ev = pca.eigenvalues(), pct = pca.contributions();
        double[][] v = pca.eigenvectors();

        assertThat(ev[0]).isGreaterThanOrEqualTo(ev[1]);
        assertThat(ev[1]).isGreaterThanOrEqualTo(ev[2]);
        assertThat(ev[2]).isGreaterThanOrEqualTo(ev[3]);
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) {
                double dot = 0;
                for (int c = 0; c < 4; c++) {
                    dot += v[i][c] * v[j][c];
                }
                assertThat(dot).as("<e%d, e%d>", i, j).isCloseTo(i == j ? 1 : 0, within(1e-12));
            }
        }
        assertThat(pct[0] + pct[1] + pct[2] + pct[3]).isCloseTo(100, within(1e-10));
        double total = ev[0] + ev[1] + ev[2] + ev[3];
        double mean = 25, var = 0;
        for (int i = 0; i < 4; i++) {
            assertThat(pct[i]).isCloseTo(100 * ev[i] / total, within(1e-10));
            var += (pct[i] - mean) * (pct[i] - mean) / 3;
        }
        assertThat(pca.contributionVariance()).isCloseTo(var, within(1e-9));
        assertThat(pca.firstComponentAngleDeg()).isCloseTo(Math.toDegrees(2 * Math.acos(Math.abs(v[0][0]))),
                within(1e-9));
        double populationVariance = 0;
        for (int i = 0; i < 4; i++) {
            populationVariance += (pct[i] - mean) * (pct[i] - mean) / 4;
            assertThat(pca.angleToIdentityDeg(i)).as("component %d", i)
                    .isCloseTo(Math.toDegrees(2 * Math.acos(Math.abs(v[i][0]))), within(1e-6));
        }
        assertThat(pca.contributionPopulationVariance()).isCloseTo(populationVariance, within(1e-9));
        assertThat(pca.angleToIdentityDeg(0)).isEqualTo(pca.firstComponentAngleDeg());
    }

    /** Eight points on the axes with sums of squares 4, 3, 3 and 0: contributions 40, 30, 30, 0 per cent. */
    @Test
    void knownCovarianceGivesTheDomainNotesExample() {
        double a = 2, b = Math.sqrt(3);
        double[][] data = {
            {a, -a, 0, 0, 0, 0, 0, 0},
            {0, 0, b, -b, 0, 0, 0, 0},
            {0, 0, 0, 0, b, -b, 0, 0},
            {0, 0, 0, 0, 0, 0, 0, 0}};

        Pca pca = Pca.of(data, 8);

        assertThat(pca.eigenvalues()).containsExactly(new double[] {8.0 / 7, 6.0 / 7, 6.0 / 7, 0}, within(1e-12));
        assertThat(pca.contributions()).containsExactly(new double[] {40, 30, 30, 0}, within(1e-9));
        assertThat(pca.contributionVariance()).isCloseTo(300, within(1e-8));
        assertThat(pca.eigenvectors()[0]).containsExactly(new double[] {1, 0, 0, 0}, within(1e-12));
        assertThat(pca.eigenvectors()[3]).containsExactly(new double[] {0, 0, 0, 1}, within(1e-12));
        assertThat(pca.firstComponentAngleDeg()).isCloseTo(0, within(1e-9));
        // the other three components lie in the x, y, z space: half a turn from the identity
        for (int i = 1; i < 4; i++) {
            assertThat(pca.angleToIdentityDeg(i)).isCloseTo(180, within(1e-9));
        }
        assertThat(pca.contributionPopulationVariance()).isCloseTo(225, within(1e-8));
    }

    /** The dominant direction (cos 30, sin 30, 0, 0) is the rotation by 60 degrees about X. */
    @Test
    void firstComponentAngleIsTwiceTheAngleFromW() {
        double c = Math.cos(Math.toRadians(30)), s = Math.sin(Math.toRadians(30));
        double[][] data = {
            {4 * c, -4 * c, -s, s, 0, 0},
            {4 * s, -4 * s, c, -c, 0, 0},
            {0, 0, 0, 0, 1, -1},
            {0, 0, 0, 0, 0, 0}};

        Pca pca = Pca.of(data, 6);

        assertThat(pca.eigenvalues()).containsExactly(new double[] {32.0 / 5, 2.0 / 5, 2.0 / 5, 0}, within(1e-12));
        assertThat(Math.abs(pca.eigenvectors()[0][0])).isCloseTo(c, within(1e-12));
        assertThat(pca.firstComponentAngleDeg()).isCloseTo(60, within(1e-9));
        // 32/5 of a total 36/5: 800/9 per cent, then 50/9 twice
        assertThat(pca.contributions()).containsExactly(new double[] {800.0 / 9, 50.0 / 9, 50.0 / 9, 0}, within(1e-9));
        double d1 = 800.0 / 9 - 25, d2 = 50.0 / 9 - 25;
        assertThat(pca.contributionVariance()).isCloseTo((d1 * d1 + 2 * d2 * d2 + 25 * 25) / 3, within(1e-8));
    }

    @Test
    void eigenvectorSignPutsTheLargestComponentPositive() {
        Pca pca = Pca.of(correlated(7, 200), 200);

        for (double[] v : pca.eigenvectors()) {
            int big = 0;
            for (int c = 1; c < 4; c++) {
                if (Math.abs(v[c]) > Math.abs(v[big])) {
                    big = c;
                }
            }
            assertThat(v[big]).isPositive();
        }
    }

    @Test
    void aComponentOutsideTheFourIsRefused() {
        Pca pca = Pca.of(correlated(9, 50), 50);

        org.assertj.core.api.Assertions.assertThatThrownBy(() -> pca.angleToIdentityDeg(4))
                .isInstanceOf(IndexOutOfBoundsException.class).hasMessageContaining("not 4");
    }

    @Test
    void fewerThanTwoPatternsAreRefused() {
        org.assertj.core.api.Assertions.assertThatIllegalArgumentException()
                .isThrownBy(() -> Pca.of(new double[4][1], 1)).withMessageContaining("at least 2");
    }
}
