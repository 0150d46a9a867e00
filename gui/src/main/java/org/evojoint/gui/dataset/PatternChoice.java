package org.evojoint.gui.dataset;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;

/** Which patterns the PCA analyses, as {@code evojoint pca --split} names them. */
public enum PatternChoice {
    ALL(null), TRAIN(Split.TRAIN), VALIDATION(Split.VALIDATION), TEST(Split.TEST);

    private final Split split;

    PatternChoice(Split split) {
        this.split = split;
    }

    /** {@code all}, {@code train}, {@code validation}, {@code test}: the CLI's {@code --split} values. */
    public String label() {
        return split == null ? "all" : split.label();
    }

    /** These patterns of {@code data}: one split, or all of them in split order. */
    public PatternSet of(Dataset data) {
        return split == null ? data.all() : data.split(split);
    }

    @Override
    public String toString() {
        return label();
    }
}
