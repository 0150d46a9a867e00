package org.evojoint.dataset;

/** What a pattern's output (the network's target) represents. */
public enum TargetKind {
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

    public String label() {
        return label;
    }

    public static TargetKind fromLabel(String label) {
        for (TargetKind t : values()) {
            if (t.label.equals(label)) {
                return t;
            }
        }
        return null;
    }
}
