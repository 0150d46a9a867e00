package org.evojoint.dataset;

/**
 * Which of the two quaternions {@code q}, {@code -q} of a sampled rotation the dataset presents as input.
 */
public enum HemisphereMode {
    /** As the sampler produced it (the swing sampler already gives {@code w >= 0}). */
    AS_SAMPLED("as-sampled"),
    /** Always {@code w >= 0}: the paper's "non-ambiguous" (non-AMB) datasets. */
    CANONICAL("canonical"),
    /** Each input's sign flipped with probability 1/2: the paper's "ambiguous" (AMB) datasets. */
    BOTH("both");

    private final String label;

    HemisphereMode(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }

    public static HemisphereMode fromLabel(String label) {
        for (HemisphereMode m : values()) {
            if (m.label.equals(label)) {
                return m;
            }
        }
        return null;
    }
}
