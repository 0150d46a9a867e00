package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * Which of the two quaternions {@code q}, {@code -q} of a sampled rotation the dataset presents as input.
 */
public enum HemisphereMode implements Labeled {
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

    @Override
    public String label() {
        return label;
    }

    public static HemisphereMode fromLabel(String label) {
        return Labeled.fromLabel(HemisphereMode.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
