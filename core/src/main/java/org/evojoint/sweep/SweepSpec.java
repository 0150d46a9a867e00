package org.evojoint.sweep;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.io.InvalidValueException;

/**
 * A sweep as its file gives it, with the base configuration inlined: the configuration's JSON tree, the keys to
 * vary with their values, the repeats per combination and the sweep seed. Immutable (the JSON trees are copied in
 * and out). {@link Sweep#of} expands it into cells.
 *
 * @param name        a label (may be empty)
 * @param description free text (may be empty)
 * @param base        the base run configuration's JSON object, as given (defaults are filled in per cell)
 * @param vary        the varied keys, in order; empty for one combination (the base alone), repeated
 * @param repeats     runs per combination of values, at least 1
 * @param seed        the sweep seed every cell's seeds derive from
 */
public record SweepSpec(String name, String description, ObjectNode base, List<Vary> vary, int repeats, long seed) {

    public static final String FORMAT = "evojoint-sweep";
    public static final int VERSION = 1;
    /** The paper repeats every experiment five times (Table III). */
    public static final int DEFAULT_REPEATS = 5;
    static final int MAX_CELLS = 1_000_000;

    public SweepSpec {
        if (name == null || description == null || base == null || vary == null) {
            throw new IllegalArgumentException("a sweep needs its name, description, base and vary list");
        }
        if (repeats < 1) {
            throw new InvalidValueException("repeats", "must be at least 1, got " + repeats);
        }
        for (int i = 0; i < vary.size(); i++) {
            for (int j = 0; j < i; j++) {
                String a = vary.get(j).key(), b = vary.get(i).key();
                if (a.equals(b) || b.startsWith(a + ".") || a.startsWith(b + ".")) {
                    throw new InvalidValueException("vary[" + i + "].key", "\"" + b + "\" overlaps vary[" + j
                            + "]'s \"" + a + "\"; vary a key or the object holding it, not both");
                }
            }
        }
        long cells = repeats;
        for (Vary v : vary) {
            cells *= v.values().size();
            if (cells > MAX_CELLS) {
                throw new InvalidValueException("vary", "gives more than " + MAX_CELLS + " cells");
            }
        }
        base = base.deepCopy();
        vary = List.copyOf(vary);
    }

    @Override
    public ObjectNode base() {
        return base.deepCopy();
    }

    /** Cells per repeat: the product of the numbers of values. */
    public int combinations() {
        int n = 1;
        for (Vary v : vary) {
            n *= v.values().size();
        }
        return n;
    }

    /** Whether {@code key} is one of the varied keys. */
    public boolean varies(String key) {
        return vary.stream().anyMatch(v -> v.key().equals(key));
    }

    /** The sweep file's JSON, base inlined (what {@code sweep.json} of a sweep directory holds). */
    public ObjectNode toJson() {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode o = f.objectNode();
        o.put("format", FORMAT);
        o.put("version", VERSION);
        o.put("name", name);
        o.put("description", description);
        o.set("base", base.deepCopy());
        ArrayNode a = o.putArray("vary");
        for (Vary v : vary) {
            ObjectNode e = a.addObject();
            e.put("key", v.key());
            ArrayNode values = e.putArray("values");
            v.values().forEach(x -> values.add(x.deepCopy()));
        }
        o.put("repeats", repeats);
        o.put("seed", seed);
        return o;
    }

    /**
     * One varied key: a configuration key by its dotted path ({@code constraint.radiusDeg}, {@code limb.axis}, or a
     * whole section such as {@code constraint}) and the JSON values it takes, in order.
     */
    public record Vary(String key, List<JsonNode> values) {

        public Vary {
            if (key == null || !key.matches("[A-Za-z][A-Za-z0-9]*(\\.[A-Za-z][A-Za-z0-9]*)*")) {
                throw new InvalidValueException("key", "must be a dotted configuration key such as"
                        + " constraint.radiusDeg, got " + (key == null ? "nothing" : "\"" + key + "\""));
            }
            if (values == null || values.isEmpty()) {
                throw new InvalidValueException("values", "must list at least one value");
            }
            List<JsonNode> copy = new ArrayList<>(values.size());
            for (JsonNode v : values) {
                copy.add(v.deepCopy());
            }
            values = List.copyOf(copy);
        }

        @Override
        public List<JsonNode> values() {
            List<JsonNode> copy = new ArrayList<>(values.size());
            values.forEach(v -> copy.add(v.deepCopy()));
            return copy;
        }

        /** The path's segments. */
        List<String> path() {
            return List.of(key.split("\\."));
        }
    }
}
