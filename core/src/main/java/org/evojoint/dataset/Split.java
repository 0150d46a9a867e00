package org.evojoint.dataset;

import java.util.List;
import java.util.Locale;

import org.evojoint.io.Labeled;

/**
 * The three pattern sets of an experiment: {@code TRAIN} trains the weights, {@code VALIDATION} scores
 * fitness during evolution (the paper's '+' patterns), {@code TEST} is kept for reporting.
 */
public enum Split implements Labeled {
    TRAIN, VALIDATION, TEST;

    /** The name used in CSV files and configuration: {@code train}, {@code validation}, {@code test}. */
    @Override
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The split named {@code label}, or {@code null} if there is none. */
    public static Split fromLabel(String label) {
        return Labeled.fromLabel(Split.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
