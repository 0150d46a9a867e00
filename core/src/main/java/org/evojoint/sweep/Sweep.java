package org.evojoint.sweep;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.random.Rng;

/**
 * A sweep expanded into its cells. Order: the combinations of values as nested loops over the varied keys in
 * the file's order, the first key outermost and the last changing fastest, and within each combination its
 * repeats 1 to R; cell {@code i} is combination {@code i / R}, repeat {@code i % R + 1}.
 *
 * <p>Seeds, from the sweep seed {@code S} with {@link Rng#stream} (the top bit cleared so that they read as
 * positive): {@code dataset.seed = stream(S, 1, repeat).nextLong() >>> 1} and
 * {@code evolution.seed = stream(S, 2, combination, repeat).nextLong() >>> 1}. The dataset seed changes with the
 * repeat, so the spread over repeats includes the sampling of the data as well as the evolution (the paper
 * repeats whole experiments); it is the same for every combination of one repeat, so that the combinations of a
 * repeat are compared on the same sampler stream. A seed key that the sweep varies is taken from its values
 * instead.
 *
 * <p>Each cell's configuration is the base's JSON tree with the cell's values put at their dotted keys (missing
 * sections created), read by {@link ConfigReader} exactly as a configuration file is: a problem names the cell,
 * its values and the key.
 */
public final class Sweep {

    /** The directory of the cells' run directories, in a sweep directory. */
    public static final String CELLS = "cells";
    static final long DATASET_STREAM = 1, EVOLUTION_STREAM = 2;

    private final SweepSpec spec;
    private final List<SweepCell> cells;

    private Sweep(SweepSpec spec, List<SweepCell> cells) {
        this.spec = spec;
        this.cells = List.copyOf(cells);
    }

    /** Expands {@code spec}, validating every cell's configuration. */
    public static Sweep of(SweepSpec spec) {
        int combinations = spec.combinations();
        int total = combinations * spec.repeats();
        int width = Math.max(4, Integer.toString(total - 1).length());
        List<SweepCell> cells = new ArrayList<>(total);
        for (int c = 0; c < combinations; c++) {
            List<JsonNode> values = valuesOf(spec, c);
            for (int r = 1; r <= spec.repeats(); r++) {
                int index = cells.size();
                String id = String.format(java.util.Locale.ROOT, "%0" + width + "d", index);
                long dataSeed = Rng.stream(spec.seed(), DATASET_STREAM, r).nextLong() >>> 1;
                long evoSeed = Rng.stream(spec.seed(), EVOLUTION_STREAM, c, r).nextLong() >>> 1;
                ObjectNode tree = spec.base();
                for (int k = 0; k < values.size(); k++) {
                    put(tree, spec.vary().get(k), k, values.get(k), id, describe(spec, values));
                }
                if (!spec.varies("dataset.seed")) {
                    section(tree, "dataset").put("seed", dataSeed);
                }
                if (!spec.varies("evolution.seed")) {
                    section(tree, "evolution").put("seed", evoSeed);
                }
                RunConfig config;
                try {
                    config = ConfigReader.fromJson(tree);
                } catch (InvalidValueException e) {
                    throw new InvalidValueException(where(id, spec, values), e.getMessage());
                }
                cells.add(new SweepCell(index, id, c, r, values, config.dataset().seed(),
                        config.evolution().seed(), config));
            }
        }
        return new Sweep(spec, cells);
    }

    public SweepSpec spec() {
        return spec;
    }

    public List<SweepCell> cells() {
        return cells;
    }

    /** {@code constraint.radiusDeg=20, limb.axis="X"}: a cell's values as its messages and displays show them. */
    public String describe(SweepCell cell) {
        return describe(spec, cell.values());
    }

    /** The text of {@code sweep.json}: the resolved sweep (base inlined), as {@link SweepReader} reads it back. */
    public String json() {
        return Json.write(spec.toJson());
    }

    /** The values of combination {@code c}: the last key changes fastest. */
    private static List<JsonNode> valuesOf(SweepSpec spec, int c) {
        List<JsonNode> out = new ArrayList<>();
        int rest = c;
        for (int k = spec.vary().size() - 1; k >= 0; k--) {
            List<JsonNode> vs = spec.vary().get(k).values();
            out.add(0, vs.get(rest % vs.size()));
            rest /= vs.size();
        }
        return out;
    }

    private static void put(ObjectNode tree, SweepSpec.Vary vary, int k, JsonNode value, String id, String values) {
        List<String> path = vary.path();
        ObjectNode o = tree;
        for (int i = 0; i < path.size() - 1; i++) {
            JsonNode next = o.get(path.get(i));
            if (next == null || next.isNull()) {
                next = o.putObject(path.get(i));
            } else if (!next.isObject()) {
                throw new InvalidValueException("vary[" + k + "].key", "\"" + vary.key() + "\" goes through "
                        + String.join(".", path.subList(0, i + 1)) + ", which is not an object in the base"
                        + " configuration (cell " + id + ", " + values + ")");
            }
            o = (ObjectNode) next;
        }
        o.set(path.get(path.size() - 1), value.deepCopy());
    }

    private static ObjectNode section(ObjectNode tree, String name) {
        JsonNode s = tree.get(name);
        // a non-object section is left for the reader to refuse, naming the key
        return s instanceof ObjectNode o ? o : s == null || s.isNull() ? tree.putObject(name) : tree.objectNode();
    }

    private static String where(String id, SweepSpec spec, List<JsonNode> values) {
        return "cell " + id + " (" + describe(spec, values) + ")";
    }

    /** {@code constraint.radiusDeg=20, limb.axis="X"}: values as compact JSON. */
    static String describe(SweepSpec spec, List<JsonNode> values) {
        StringBuilder sb = new StringBuilder();
        for (int k = 0; k < values.size(); k++) {
            sb.append(k == 0 ? "" : ", ").append(spec.vary().get(k).key()).append('=').append(compact(values.get(k)));
        }
        return sb.toString();
    }

    static String compact(JsonNode v) {
        return v.toString();
    }
}
