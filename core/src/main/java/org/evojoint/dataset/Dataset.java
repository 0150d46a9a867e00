package org.evojoint.dataset;

import java.util.EnumMap;
import java.util.Map;

/**
 * The three splits of a dataset, with the number of drawn points each split excluded because their nearest
 * boundary point was not unique (0 for datasets read from files, where that is unknown).
 */
public final class Dataset {

    private final EnumMap<Split, PatternSet> splits;
    private final EnumMap<Split, Integer> excluded;

    public Dataset(Map<Split, PatternSet> splits, Map<Split, Integer> excluded) {
        this.splits = new EnumMap<>(Split.class);
        this.excluded = new EnumMap<>(Split.class);
        for (Split s : Split.values()) {
            this.splits.put(s, splits.getOrDefault(s, PatternSet.empty()));
            this.excluded.put(s, excluded.getOrDefault(s, 0));
        }
    }

    public PatternSet split(Split s) {
        return splits.get(s);
    }

    public PatternSet train() {
        return splits.get(Split.TRAIN);
    }

    public PatternSet validation() {
        return splits.get(Split.VALIDATION);
    }

    public PatternSet test() {
        return splits.get(Split.TEST);
    }

    public int excluded(Split s) {
        return excluded.get(s);
    }

    public int totalExcluded() {
        return excluded.values().stream().mapToInt(Integer::intValue).sum();
    }

    public int totalSize() {
        return splits.values().stream().mapToInt(PatternSet::size).sum();
    }

    /** All patterns, in split order. */
    public PatternSet all() {
        return PatternSet.concat(train(), validation(), test());
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Dataset && splits.equals(((Dataset) o).splits)
                && excluded.equals(((Dataset) o).excluded);
    }

    @Override
    public int hashCode() {
        return splits.hashCode();
    }
}
