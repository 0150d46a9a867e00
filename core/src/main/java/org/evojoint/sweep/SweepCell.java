package org.evojoint.sweep;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.RunConfig;

/**
 * One run of a sweep: a combination of the varied values and a repeat, with its seeds and its validated
 * configuration. Immutable.
 *
 * @param index         0-based position in the sweep's order
 * @param id            the cell's name and the name of its run directory ({@code 0007})
 * @param combination   0-based index of the combination of values
 * @param repeat        1-based repeat of that combination
 * @param values        the varied keys' values, in the sweep's order of keys ({@link SweepSpec#keys()})
 * @param labels        the labels of the values of the sweep's labelled entries, in their order (often none)
 * @param datasetSeed   the configuration's {@code dataset.seed}
 * @param evolutionSeed the configuration's {@code evolution.seed}
 * @param config        the cell's run configuration
 */
public record SweepCell(int index, String id, int combination, int repeat, List<JsonNode> values, List<String> labels,
                        long datasetSeed,
                        long evolutionSeed, RunConfig config) {

    public SweepCell {
        List<JsonNode> copy = new ArrayList<>(values.size());
        values.forEach(v -> copy.add(v.deepCopy()));
        values = List.copyOf(copy);
        labels = List.copyOf(labels);
    }

    @Override
    public List<JsonNode> values() {
        List<JsonNode> copy = new ArrayList<>(values.size());
        values.forEach(v -> copy.add(v.deepCopy()));
        return copy;
    }

    /** The run directory, relative to the sweep directory. */
    public String dir() {
        return Sweep.CELLS + "/" + id;
    }
}
