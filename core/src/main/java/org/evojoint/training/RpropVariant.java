package org.evojoint.training;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * The four RPROP variants. "+" variants revert the last weight step after a gradient sign change (weight
 * backtracking); "i" variants (Igel and Huesken 2000) set the gradient to zero after a sign change, and
 * iRprop+ backtracks only when the error went up.
 */
public enum RpropVariant implements Labeled {
    /** Riedmiller and Braun (1993), with weight backtracking. */
    RPROP_PLUS("rprop+"),
    /** Without weight backtracking. */
    RPROP_MINUS("rprop-"),
    /** Backtracking only when the error increased. */
    IRPROP_PLUS("irprop+"),
    /** No backtracking; no step after a sign change. SNNS's Rprop and torch.optim.Rprop behave like this. */
    IRPROP_MINUS("irprop-");

    private final String label;

    RpropVariant(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static RpropVariant fromLabel(String label) {
        return Labeled.fromLabel(RpropVariant.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
