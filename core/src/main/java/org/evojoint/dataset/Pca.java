package org.evojoint.dataset;

import org.ejml.data.Complex_F64;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.factory.DecompositionFactory_DDRM;
import org.ejml.interfaces.decomposition.EigenDecomposition_F64;

/**
 * Principal component analysis of the input quaternions of a pattern set, the analysis of the paper's
 * section 3.1 and Table II.
 *
 * <p>The matrix decomposed is, by default ({@link PcaConvention#CENTRED}), the 4x4 sample covariance (divisor
 * {@code n - 1}) of the inputs taken as 4-vectors {@code (w, x, y, z)}; with {@link PcaConvention#UNCENTRED} it is
 * the second-moment matrix {@code (1/n) sum q q^T} about the origin. Eigen-pairs come from EJML's symmetric eigen-decomposition, sorted by decreasing
 * eigenvalue; eigenvalues within 1e-12 of the trace of zero (rounding noise) are reported as 0.
 * Each eigenvector's sign is fixed so that its largest-magnitude component is positive.
 *
 * @param patterns             number of inputs analysed
 * @param convention           which matrix was decomposed
 * @param mean                 the mean input {@code (w, x, y, z)}
 * @param eigenvalues          descending
 * @param eigenvectors         {@code eigenvectors[i]} is the unit principal component {@code i}
 * @param contributions        each eigenvalue as a percentage of their sum
 * @param contributionVariance the sample variance (divisor 3) of the four percentages: Table II's "variance
 *                             of eigenvector contributions" (40, 30, 30, 0 per cent gives 300)
 * @param firstComponentAngleDeg the rotation angle in degrees between the first principal component, read as
 *                             a unit quaternion, and the identity: {@code 2 acos |e1.w|}
 *                             ({@link #angleToIdentityDeg(int) angleToIdentityDeg(0)})
 */
public record Pca(int patterns, PcaConvention convention, double[] mean, double[] eigenvalues, double[][] eigenvectors,
                  double[] contributions, double contributionVariance, double firstComponentAngleDeg) {

    /** The centred PCA of the inputs of {@code set}, which needs at least 2 patterns. */
    public static Pca of(PatternSet set) {
        return of(set, PcaConvention.CENTRED);
    }

    /** The PCA of the inputs of {@code set} under {@code convention}; at least 2 patterns. */
    public static Pca of(PatternSet set, PcaConvention convention) {
        return of(set.inputs(), set.size(), convention);
    }

    /** The centred PCA of the 4-vectors {@code data[c][i]} for {@code i < n}. */
    public static Pca of(double[][] data, int n) {
        return of(data, n, PcaConvention.CENTRED);
    }

    /** The PCA of the 4-vectors {@code data[c][i]} for {@code i < n} under {@code convention}. */
    public static Pca of(double[][] data, int n, PcaConvention convention) {
        java.util.Objects.requireNonNull(convention, "convention");
        if (n < 2) {
            throw new IllegalArgumentException("PCA needs at least 2 patterns, got " + n);
        }
        double[] mean = new double[4];
        for (int c = 0; c < 4; c++) {
            double s = 0;
            for (int i = 0; i < n; i++) {
                s += data[c][i];
            }
            mean[c] = s / n;
        }
        boolean centred = convention == PcaConvention.CENTRED;
        double[] about = centred ? mean : new double[4];
        double divisor = centred ? n - 1 : n;
        DMatrixRMaj cov = new DMatrixRMaj(4, 4);
        for (int a = 0; a < 4; a++) {
            for (int b = a; b < 4; b++) {
                double s = 0;
                for (int i = 0; i < n; i++) {
                    s += (data[a][i] - about[a]) * (data[b][i] - about[b]);
                }
                cov.set(a, b, s / divisor);
                cov.set(b, a, s / divisor);
            }
        }
        double trace = cov.get(0, 0) + cov.get(1, 1) + cov.get(2, 2) + cov.get(3, 3);
        EigenDecomposition_F64<DMatrixRMaj> eig = DecompositionFactory_DDRM.eig(4, true, true);
        if (!eig.decompose(cov)) {
            throw new ArithmeticException("the eigen-decomposition of the input covariance failed");
        }
        Integer[] order = {0, 1, 2, 3};
        double[] raw = new double[4];
        for (int i = 0; i < 4; i++) {
            Complex_F64 ev = eig.getEigenvalue(i);
            raw[i] = ev.real;
        }
        java.util.Arrays.sort(order, (i, j) -> Double.compare(raw[j], raw[i]));
        double[] values = new double[4];
        double[][] vectors = new double[4][4];
        for (int r = 0; r < 4; r++) {
            int i = order[r];
            values[r] = Math.abs(raw[i]) <= 1e-12 * trace ? 0 : raw[i]; // rounding noise of a zero eigenvalue
            DMatrixRMaj vec = eig.getEigenVector(i);
            double norm = 0;
            int big = 0;
            for (int c = 0; c < 4; c++) {
                norm += vec.get(c) * vec.get(c);
                if (Math.abs(vec.get(c)) > Math.abs(vec.get(big))) {
                    big = c;
                }
            }
            double sign = vec.get(big) < 0 ? -1 : 1;
            for (int c = 0; c < 4; c++) {
                vectors[r][c] = sign * vec.get(c) / Math.sqrt(norm);
            }
        }
        double total = values[0] + values[1] + values[2] + values[3];
        double[] pct = new double[4];
        double mp = 0;
        for (int r = 0; r < 4; r++) {
            pct[r] = total > 0 ? 100 * values[r] / total : 25;
            mp += pct[r] / 4;
        }
        double var = 0;
        for (int r = 0; r < 4; r++) {
            var += (pct[r] - mp) * (pct[r] - mp) / 3;
        }
        return new Pca(n, convention, mean, values, vectors, pct, var, angleToIdentity(vectors[0]));
    }

    /**
     * The rotation angle in degrees between principal component {@code component} (0 for the first), read as a
     * unit quaternion, and the identity: {@code 2 acos |e.w|}, from 0 (the component is the w axis) to 180 (it
     * lies in the x, y, z space). The absolute value makes it independent of the eigenvector's sign, as a
     * quaternion and its negation are the same rotation.
     */
    public double angleToIdentityDeg(int component) {
        if (component < 0 || component >= 4) {
            throw new IndexOutOfBoundsException("a PCA of quaternions has components 0 to 3, not " + component);
        }
        return angleToIdentity(eigenvectors[component]);
    }

    /**
     * The population variance (divisor 4) of the four percentage contributions: {@code 3/4} of
     * {@link #contributionVariance()}, the sample variance that Table II reports: 40, 30, 30 and 0 per cent give
     * 225 here and 300 there.
     */
    public double contributionPopulationVariance() {
        return contributionVariance * 3 / 4;
    }

    /** {@code 2 acos |e.w|} in degrees, through atan2, which stays accurate near 0 and 180. */
    private static double angleToIdentity(double[] e) {
        return Math.toDegrees(2 * Math.atan2(Math.sqrt(e[1] * e[1] + e[2] * e[2] + e[3] * e[3]), Math.abs(e[0])));
    }
}
