package org.evojoint.training;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * The training error that the stopping criterion compares with {@code training.stopError}.
 *
 * <p>Why a choice: the paper's Table I stops at an "MSE" of 0.001, yet its Table III reports test MSEs of
 * 3.3e-4 (regular) to 1.2e-3 (irregular), below that stopping error, so the criterion cannot have been applied
 * to the MSE it reports. SNNS (NetGEN's network manager) batch scripts compare the SSE, or SNNS's "MSE", which
 * is the SSE per pattern. evojoint offers all three. Measured (docs/evolution.md), the per-pattern reading is the
 * one that reproduces Table III's regular MSE, so the faithful profile (samples/paper/) uses
 * {@link #SSE_PER_PATTERN}; {@link #SSE} stays the default so that earlier runs reproduce.
 */
public enum StopMeasure implements Labeled {
    /** The training SSE, summed over patterns and outputs. */
    SSE("sse"),
    /** SSE per pattern (SNNS's "MSE"). */
    SSE_PER_PATTERN("sse-per-pattern"),
    /** SSE per pattern and output, the MSE that evojoint reports everywhere else. */
    MSE("mse");

    private final String label;

    StopMeasure(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    /** The measure's value for a training SSE over {@code patterns} patterns of {@code outputs} outputs. */
    public double of(double sse, int patterns, int outputs) {
        switch (this) {
            case SSE: return sse;
            case SSE_PER_PATTERN: return sse / patterns;
            default: return sse / ((double) patterns * outputs);
        }
    }

    public static StopMeasure fromLabel(String label) {
        return Labeled.fromLabel(StopMeasure.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
