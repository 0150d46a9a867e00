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
    CORRECTED("corrected"),
    /**
     * The nearest valid limb direction {@code b} (unit; {@code b = u = q a q*} when {@code q} is valid) as the pure
     * quaternion {@code (0, b)}: the map {@code u -> b} is the identity inside the region, a projection along an
     * edge and a constant near a vertex, simpler than {@code k}'s. The network's {@code w} output is trained
     * towards 0 and ignored when applied; the correction is {@code between(u, b^)}, {@code b^} the unit
     * {@code (x, y, z)} of the output. A direction has no second quaternion, so no target hemisphere.
     */
    ENDPOINT("endpoint");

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
