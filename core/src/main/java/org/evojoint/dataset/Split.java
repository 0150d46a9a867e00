package org.evojoint.dataset;

import java.util.Locale;

/**
 * The three pattern sets of an experiment: {@code TRAIN} trains the weights, {@code VALIDATION} scores
 * fitness during evolution (the paper's '+' patterns), {@code TEST} is kept for reporting.
 */
public enum Split {
    TRAIN, VALIDATION, TEST;

    /** The name used in CSV files and configuration: {@code train}, {@code validation}, {@code test}. */
    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The split named {@code label}, or {@code null} if there is none. */
    public static Split fromLabel(String label) {
        for (Split s : values()) {
            if (s.label().equals(label)) {
                return s;
            }
        }
        return null;
    }
}
