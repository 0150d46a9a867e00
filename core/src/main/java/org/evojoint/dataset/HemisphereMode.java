package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * Which of the two quaternions {@code q}, {@code -q} of a sampled rotation the dataset presents as input.
 */
public enum HemisphereMode implements Labeled {
    /** As the sampler produced it (the swing sampler already gives {@code w >= 0}; the paper sampler may not). */
    AS_SAMPLED("as-sampled"),
    /** Always {@code w >= 0}; with the paper sampler, the paper's "non-ambiguous" (non-AMB) datasets. */
    CANONICAL("canonical"),
    /**
     * Each input's sign flipped with probability 1/2: evojoint's own experiment. The paper's "ambiguous" (AMB)
     * datasets are the paper sampler's inputs {@link #AS_SAMPLED}, whose other-side quaternions come from swings
     * past a half turn.
     */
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
