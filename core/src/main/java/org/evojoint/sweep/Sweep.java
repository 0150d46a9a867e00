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
            int[] picks = picksOf(spec, c);
            List<JsonNode> values = valuesOf(spec, picks);
            List<String> labels = labelsOf(spec, picks);
            String described = describe(spec, values, labels);
            for (int r = 1; r <= spec.repeats(); r++) {
                int index = cells.size();
                String id = String.format(java.util.Locale.ROOT, "%0" + width + "d", index);
                long dataSeed = Rng.stream(spec.seed(), DATASET_STREAM, r).nextLong() >>> 1;
                long evoSeed = Rng.stream(spec.seed(), EVOLUTION_STREAM, c, r).nextLong() >>> 1;
                ObjectNode tree = spec.base();
                int k = 0;
                for (int e = 0; e < spec.vary().size(); e++) {
                    SweepSpec.Vary vary = spec.vary().get(e);
                    for (int m = 0; m < vary.keys().size(); m++, k++) {
                        put(tree, vary, e, m, values.get(k), id, described);
                    }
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
                    throw new InvalidValueException("cell " + id + " (" + described + ")", e.getMessage());
                }
                cells.add(new SweepCell(index, id, c, r, values, labels, config.dataset().seed(),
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

    /**
     * {@code constraint.radiusDeg=20, limb.axis="X"}, or {@code joint=p01-concave-9v-Y} for labelled values: a cell's
     * values as its messages and displays show them.
     */
    public String describe(SweepCell cell) {
        return describe(spec, cell.values(), cell.labels());
    }

    /**
     * {@code joint=p01-concave-13v-Z-off}: the labels of a cell's labelled values alone (empty when the sweep labels
     * none), short enough for a line redrawn in place.
     */
    public String labels(SweepCell cell) {
        StringBuilder sb = new StringBuilder();
        int l = 0;
        for (SweepSpec.Vary v : spec.vary()) {
            if (v.labelled()) {
                sb.append(sb.length() == 0 ? "" : ", ").append(v.name()).append('=').append(cell.labels().get(l++));
            }
        }
        return sb.toString();
    }

    /** The text of {@code sweep.json}: the resolved sweep (base inlined), as {@link SweepReader} reads it back. */
    public String json() {
        return Json.write(spec.toJson());
    }

    /** Which value of each entry combination {@code c} takes: the last entry changes fastest. */
    private static int[] picksOf(SweepSpec spec, int c) {
        int[] picks = new int[spec.vary().size()];
        int rest = c;
        for (int e = picks.length - 1; e >= 0; e--) {
            int n = spec.vary().get(e).size();
            picks[e] = rest % n;
            rest /= n;
        }
        return picks;
    }

    /** One value per varied key, entry by entry. */
    private static List<JsonNode> valuesOf(SweepSpec spec, int[] picks) {
        List<JsonNode> out = new ArrayList<>();
        for (int e = 0; e < picks.length; e++) {
            out.addAll(spec.vary().get(e).values().get(picks[e]));
        }
        return out;
    }

    /** One label per labelled entry. */
    private static List<String> labelsOf(SweepSpec spec, int[] picks) {
        List<String> out = new ArrayList<>();
        for (int e = 0; e < picks.length; e++) {
            SweepSpec.Vary v = spec.vary().get(e);
            if (v.labelled()) {
                out.add(v.labels().get(picks[e]));
            }
        }
        return out;
    }

    private static void put(ObjectNode tree, SweepSpec.Vary vary, int e, int m, JsonNode value, String id,
                            String values) {
        List<String> path = vary.path(m);
        ObjectNode o = tree;
        for (int i = 0; i < path.size() - 1; i++) {
            JsonNode next = o.get(path.get(i));
            if (next == null || next.isNull()) {
                next = o.putObject(path.get(i));
            } else if (!next.isObject()) {
                throw new InvalidValueException("vary[" + e + "]." + vary.keyName(m), "\"" + vary.keys().get(m)
                        + "\" goes through " + String.join(".", path.subList(0, i + 1)) + ", which is not an object"
                        + " in the base configuration (cell " + id + ", " + values + ")");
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

    /**
     * {@code constraint.radiusDeg=20, limb.axis="X"}: values as compact JSON, entry by entry; a labelled entry's
     * values as {@code name=label} ({@code joint=p01-concave-9v-Y}) instead.
     */
    static String describe(SweepSpec spec, List<JsonNode> values, List<String> labels) {
        StringBuilder sb = new StringBuilder();
        int k = 0, l = 0;
        for (SweepSpec.Vary v : spec.vary()) {
            if (v.labelled()) {
                sb.append(sb.length() == 0 ? "" : ", ").append(v.name()).append('=').append(labels.get(l++));
                k += v.keys().size();
                continue;
            }
            for (String key : v.keys()) {
                sb.append(sb.length() == 0 ? "" : ", ").append(key).append('=').append(compact(values.get(k++)));
            }
        }
        return sb.toString();
    }

    static String compact(JsonNode v) {
        return v.toString();
    }
}
