package org.evojoint.gui.dataset;

import java.util.Locale;

import org.evojoint.dataset.PatternSet;

/**
 * One row of the dataset view's counts: a split (or all of them) with its valid and invalid patterns and the drawn
 * points it excluded, as {@code evojoint dataset} prints them.
 *
 * @param split    {@code train}, {@code validation}, {@code test} or {@code all}
 * @param patterns how many patterns
 * @param invalid  how many of them are invalid (outside the constraint)
 * @param excluded drawn points left out because their nearest boundary point was not unique
 */
public record SplitCounts(String split, int patterns, int invalid, int excluded) {

    public SplitCounts {
        if (split == null || patterns < 0 || invalid < 0 || invalid > patterns || excluded < 0) {
            throw new IllegalArgumentException("split counts need a name and 0 <= invalid <= patterns");
        }
    }

    static SplitCounts of(String split, PatternSet set, int excluded) {
        return new SplitCounts(split, set.size(), set.invalidCount(), excluded);
    }

    public int valid() {
        return patterns - invalid;
    }

    /** The invalid share as the CLI prints it: {@code 97.00%} (0.00% for no patterns). */
    public String invalidShareText() {
        return String.format(Locale.ROOT, "%.2f%%", patterns == 0 ? 0.0 : 100.0 * invalid / patterns);
    }
}
