package org.evojoint.training;

/**
 * The four RPROP variants. "+" variants revert the last weight step after a gradient sign change (weight
 * backtracking); "i" variants (Igel and Huesken 2000) set the gradient to zero after a sign change, and
 * iRprop+ backtracks only when the error went up.
 */
public enum RpropVariant {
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

    public String label() {
        return label;
    }

    public static RpropVariant fromLabel(String label) {
        for (RpropVariant v : values()) {
            if (v.label.equals(label)) {
                return v;
            }
        }
        return null;
    }
}
