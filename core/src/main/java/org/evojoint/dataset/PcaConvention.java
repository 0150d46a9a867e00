package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * Which 4x4 matrix a {@link Pca} decomposes. The paper does not say; the two conventions give different figures
 * for the same dataset (see docs/paper-datasets.md), so both are offered.
 */
public enum PcaConvention implements Labeled {
    /** The sample covariance about the mean input (divisor {@code n - 1}): evojoint's default. */
    CENTRED("centred"),
    /**
     * The second-moment matrix {@code (1/n) sum q q^T}, about the origin. It is the same for {@code q} and
     * {@code -q}, so it cannot tell a dataset from its hemisphere-mapped copy; uniform swings give contributions
     * near 50/25/25/0 per cent, Table II's magnitude.
     */
    UNCENTRED("uncentred");

    private final String label;

    PcaConvention(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static PcaConvention fromLabel(String label) {
        return Labeled.fromLabel(PcaConvention.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
