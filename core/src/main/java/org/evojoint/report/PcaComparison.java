package org.evojoint.report;

import org.evojoint.dataset.Pca;

/**
 * Two PCAs of one repeat's training inputs compared component by component, as Figs. 9 to 11 compare the
 * ambiguous (AMB) and the non-ambiguous (non-AMB) datasets. Components correspond by rank (first with first).
 *
 * <p>An eigenvector's sign is arbitrary ({@link Pca} fixes it by its largest component, which two nearly equal
 * vectors may not share), so before differencing each component of {@code b} is negated when its dot product
 * with the same component of {@code a} is negative: the difference is then that of the directions, not of a sign
 * convention. Immutable.
 *
 * @param difference          the Frobenius norm of the difference of the two 4x4 principal-component matrices
 *                            (rows the unit eigenvectors, sign-aligned): Fig. 9's "length of the difference"
 * @param angleDeg            per component, the rotation angle between the two components read as unit
 *                            quaternions, {@code 2 acos |<a_i, b_i>|} in degrees (the geodesic angle of
 *                            docs; sign-free): Fig. 10
 * @param contributionChange  per component, {@code a}'s contribution minus {@code b}'s, in percentage points:
 *                            Fig. 11
 */
public record PcaComparison(double difference, double[] angleDeg, double[] contributionChange) {

    public PcaComparison {
        angleDeg = angleDeg.clone();
        contributionChange = contributionChange.clone();
    }

    @Override
    public double[] angleDeg() {
        return angleDeg.clone();
    }

    @Override
    public double[] contributionChange() {
        return contributionChange.clone();
    }

    /** {@code a} against {@code b}. */
    public static PcaComparison of(Pca a, Pca b) {
        double ss = 0;
        double[] angle = new double[4], change = new double[4];
        for (int i = 0; i < 4; i++) {
            double[] u = a.eigenvectors()[i], v = b.eigenvectors()[i];
            double dot = 0;
            for (int c = 0; c < 4; c++) {
                dot += u[c] * v[c];
            }
            double sign = dot < 0 ? -1 : 1;
            double dd = 0;
            for (int c = 0; c < 4; c++) {
                double d = u[c] - sign * v[c];
                dd += d * d;
            }
            ss += dd;
            // 2 acos |<u, v>| through atan2 of |u - v| and |u + v| (sign-aligned), accurate near 0
            double sum = 0;
            for (int c = 0; c < 4; c++) {
                double s = u[c] + sign * v[c];
                sum += s * s;
            }
            angle[i] = Math.toDegrees(4 * Math.atan2(Math.sqrt(dd), Math.sqrt(sum)));
            change[i] = a.contributions()[i] - b.contributions()[i];
        }
        return new PcaComparison(Math.sqrt(ss), angle, change);
    }
}
