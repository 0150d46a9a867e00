package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;

/** What a pattern's output (the network's target) represents. */
public enum TargetKind implements Labeled {
    /** The correction {@code k}: the identity when valid, otherwise the minimal rotation to the boundary. */
    CORRECTION("correction"),
    /**
     * The corrected orientation {@code q' = k q}, on the input's side of the hypersphere ({@code <q', q> >= 0}),
     * so that the target is continuous in the input.
     */
    CORRECTED("corrected");

    private final String label;

    TargetKind(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static TargetKind fromLabel(String label) {
        return Labeled.fromLabel(TargetKind.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
