package org.evojoint.report;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;

/**
 * A complete cell of a sweep directory, as the report sees it: its place in the sweep, its varied values (JSON,
 * in the order of the sweep's keys), its seeds, its run directory, its configuration and its summary. Immutable
 * (the JSON values are copied in and out).
 *
 * @param id            the cell's id ({@code 0007})
 * @param index         its 0-based position in the sweep
 * @param combination   its 0-based combination of values
 * @param repeat        its 1-based repeat
 * @param values        the varied values, in the order of the sweep's keys
 * @param picks         which value of each entry of the sweep's {@code vary} the cell takes (0-based)
 * @param datasetSeed   the dataset seed
 * @param evolutionSeed the evolution seed
 * @param dir           its run directory
 * @param config        its configuration ({@code config.json})
 * @param summary       its {@code summary.json}
 */
public record CellResult(String id, int index, int combination, int repeat, List<JsonNode> values,
                         List<Integer> picks, long datasetSeed, long evolutionSeed, Path dir, RunConfig config,
                         CellSummary summary) {

    public CellResult {
        values = copy(values);
        picks = List.copyOf(picks);
    }

    @Override
    public List<JsonNode> values() {
        return copy(values);
    }

    /**
     * Value {@code k} as compact JSON ({@code 20}, {@code "X"}), as the report shows the value of an entry without
     * labels ({@link SweepResults#shown}).
     */
    public String label(int k) {
        return values.get(k).toString();
    }

    /** The constraint's shape: the joint's kind, cone or polygon. */
    public ConstraintConfig.Shape kind() {
        return config.constraint().shape();
    }

    /** The cone radius in degrees, or NaN for a polygon. */
    public double radiusDeg() {
        return config.constraint() instanceof ConstraintConfig.Cone c ? c.radiusDeg() : Double.NaN;
    }

    private static List<JsonNode> copy(List<JsonNode> values) {
        List<JsonNode> c = new ArrayList<>(values.size());
        values.forEach(v -> c.add(v.deepCopy()));
        return List.copyOf(c);
    }
}
