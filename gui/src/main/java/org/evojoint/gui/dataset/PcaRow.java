package org.evojoint.gui.dataset;

import java.util.Locale;

import org.evojoint.dataset.Pca;

/**
 * One principal component as the dataset view's table shows it, with the numbers core's {@link Pca} computed and
 * their text in the formats {@code evojoint pca} prints.
 *
 * @param component        1 to 4, by decreasing eigenvalue
 * @param eigenvalue       its eigenvalue
 * @param contribution     its eigenvalue as a percentage of their sum
 * @param angleToIdentity  the rotation in degrees between the component, read as a unit quaternion, and the
 *                         identity
 * @param eigenvector      the unit component {@code (w, x, y, z)}
 */
public record PcaRow(int component, double eigenvalue, double contribution, double angleToIdentity,
                     double[] eigenvector) {

    public PcaRow {
        if (component < 1 || component > 4 || eigenvector == null || eigenvector.length != 4) {
            throw new IllegalArgumentException("a PCA row is one of 4 components with a 4-vector");
        }
        eigenvector = eigenvector.clone();
    }

    /** Row {@code i} (0-based) of {@code pca}. */
    static PcaRow of(Pca pca, int i) {
        return new PcaRow(i + 1, pca.eigenvalues()[i], pca.contributions()[i], pca.angleToIdentityDeg(i),
                pca.eigenvectors()[i]);
    }

    @Override
    public double[] eigenvector() {
        return eigenvector.clone();
    }

    /** {@code 0.255449}: six significant digits. */
    public String eigenvalueText() {
        return String.format(Locale.ROOT, "%.6g", eigenvalue);
    }

    /** {@code 45.443%}. */
    public String contributionText() {
        return String.format(Locale.ROOT, "%.3f%%", contribution);
    }

    /** {@code 178.9723}: degrees to four decimals. */
    public String angleText() {
        return String.format(Locale.ROOT, "%.4f", angleToIdentity);
    }

    /** {@code (-0.008968, +0.972203, +0.000000, -0.233969)}; values that round to zero print as +0.000000. */
    public String eigenvectorText() {
        return String.format(Locale.ROOT, "(%+.6f, %+.6f, %+.6f, %+.6f)", clean(eigenvector[0]), clean(eigenvector[1]),
                clean(eigenvector[2]), clean(eigenvector[3]));
    }

    private static double clean(double v) {
        return Math.abs(v) < 5e-7 ? 0.0 : v;
    }
}
