package org.evojoint.sweep;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.io.InvalidValueException;

/**
 * A sweep as its file gives it, with the base configuration inlined and families expanded: the configuration's JSON
 * tree, the entries of keys to vary (one key, or several set together) with their values, the repeats per
 * combination and the sweep seed. Immutable (the JSON trees are copied in
 * and out). {@link Sweep#of} expands it into cells.
 *
 * @param name        a label (may be empty)
 * @param description free text (may be empty)
 * @param base        the base run configuration's JSON object, as given (defaults are filled in per cell)
 * @param vary        the entries of varied keys, in order; empty for one combination (the base alone), repeated
 * @param repeats     runs per combination of values, at least 1
 * @param seed        the sweep seed every cell's seeds derive from
 */
public record SweepSpec(String name, String description, ObjectNode base, List<Vary> vary, int repeats, long seed) {

    public static final String FORMAT = "evojoint-sweep";
    public static final int VERSION = 1;
    /** The paper repeats every experiment five times (Table III). */
    public static final int DEFAULT_REPEATS = 5;
    static final int MAX_CELLS = 1_000_000;

    /** The index's own columns, which no label name may take. */
    static final List<String> INDEX_COLUMNS = List.of("id", "index", "combination", "repeat", "datasetSeed",
            "evolutionSeed", "dir", "status", "summary");

    public SweepSpec {
        if (name == null || description == null || base == null || vary == null) {
            throw new IllegalArgumentException("a sweep needs its name, description, base and vary list");
        }
        if (repeats < 1) {
            throw new InvalidValueException("repeats", "must be at least 1, got " + repeats);
        }
        checkKeysApart(vary);
        checkLabelNames(vary);
        long cells = repeats;
        for (Vary v : vary) {
            cells *= v.size();
            if (cells > MAX_CELLS) {
                throw new InvalidValueException("vary", "gives more than " + MAX_CELLS + " cells");
            }
        }
        base = base.deepCopy();
        vary = List.copyOf(vary);
    }

    /** No key is varied twice, nor together with the object holding it, within an entry or across entries. */
    private static void checkKeysApart(List<Vary> vary) {
        for (int i = 0; i < vary.size(); i++) {
            for (int m = 0; m < vary.get(i).keys().size(); m++) {
                String b = vary.get(i).keys().get(m);
                for (int j = 0; j <= i; j++) {
                    List<String> earlier = j < i ? vary.get(j).keys() : vary.get(i).keys().subList(0, m);
                    for (String a : earlier) {
                        if (a.equals(b) || b.startsWith(a + ".") || a.startsWith(b + ".")) {
                            String whose = j < i ? "vary[" + j + "]'s" : "this entry's";
                            throw new InvalidValueException("vary[" + i + "]." + vary.get(i).keyName(m), "\"" + b
                                    + "\" overlaps " + whose + " \"" + a + "\"; vary a key or the object holding it,"
                                    + " not both");
                        }
                    }
                }
            }
        }
    }

    /** Label names are distinct, and neither an index column nor a varied key. */
    private static void checkLabelNames(List<Vary> vary) {
        List<String> names = new ArrayList<>();
        List<String> keys = vary.stream().flatMap(v -> v.keys().stream()).toList();
        for (int i = 0; i < vary.size(); i++) {
            String n = vary.get(i).name();
            if (n.isEmpty()) {
                continue;
            }
            if (names.contains(n) || INDEX_COLUMNS.contains(n) || keys.contains(n)) {
                throw new InvalidValueException("vary[" + i + "].name", "\"" + n + "\" is already a column of the"
                        + " index (" + (names.contains(n) ? "another entry's labels" : INDEX_COLUMNS.contains(n)
                        ? "one of " + String.join(", ", INDEX_COLUMNS) : "a varied key") + "); give another name");
            }
            names.add(n);
        }
    }

    @Override
    public ObjectNode base() {
        return base.deepCopy();
    }

    /** Cells per repeat: the product of the numbers of values. */
    public int combinations() {
        int n = 1;
        for (Vary v : vary) {
            n *= v.size();
        }
        return n;
    }

    /** Whether {@code key} is one of the varied keys. */
    public boolean varies(String key) {
        return keys().contains(key);
    }

    /** Every varied key, entry by entry: the columns of the index, and the order of a cell's values. */
    public List<String> keys() {
        return vary.stream().flatMap(v -> v.keys().stream()).toList();
    }

    /** Whether any entry labels its values (the index then has label columns and fields). */
    public boolean labelled() {
        return vary.stream().anyMatch(Vary::labelled);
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
        vary.forEach(v -> a.add(v.toJson()));
        o.put("repeats", repeats);
        o.put("seed", seed);
        return o;
    }

    /**
     * One entry of {@code vary}: one configuration key by its dotted path ({@code constraint.radiusDeg},
     * {@code limb.axis}, or a whole section such as {@code constraint}), or several keys set together, with the
     * values they take in order, each a tuple of one JSON value per key; optionally a label per value (the
     * index and the displays show {@code joint=p01-concave-9v-Y} for it), and the family the values were generated
     * from.
     *
     * @param keys   the keys, at least one; several are set together
     * @param values the tuples, at least one, each of {@code keys.size()} values
     * @param name   what the labels are called ({@code joint}); empty when there are no labels
     * @param labels one distinct label per value, or none
     * @param family the resolved family spec the values were generated from, or null: a record of their origin,
     *               never expanded again once the values are there
     */
    public record Vary(List<String> keys, List<List<JsonNode>> values, String name, List<String> labels,
                       ObjectNode family) {

        private static final String KEY = "[A-Za-z][A-Za-z0-9]*(\\.[A-Za-z][A-Za-z0-9]*)*";
        private static final String NAME = "[A-Za-z][A-Za-z0-9_-]*";

        public Vary {
            if (keys == null || keys.isEmpty()) {
                throw new InvalidValueException("keys", "must list at least one key");
            }
            for (int i = 0; i < keys.size(); i++) {
                String key = keys.get(i);
                if (key == null || !key.matches(KEY)) {
                    throw new InvalidValueException(keys.size() == 1 ? "key" : "keys[" + i + "]", "must be a dotted"
                            + " configuration key such as constraint.radiusDeg, got "
                            + (key == null ? "nothing" : "\"" + key + "\""));
                }
            }
            if (values == null || values.isEmpty()) {
                throw new InvalidValueException("values", "must list at least one value");
            }
            List<List<JsonNode>> copy = new ArrayList<>(values.size());
            for (int i = 0; i < values.size(); i++) {
                List<JsonNode> t = values.get(i);
                if (t == null || t.size() != keys.size()) {
                    throw new InvalidValueException("values[" + i + "]", "must be a list of " + keys.size()
                            + " values, one for each of keys, got " + (t == null ? "nothing" : t.size()));
                }
                copy.add(copyOf(t));
            }
            values = List.copyOf(copy);
            name = name == null ? "" : name;
            labels = labels == null ? List.of() : List.copyOf(labels);
            if (!labels.isEmpty() && labels.size() != values.size()) {
                throw new InvalidValueException("labels", "must give one label for each of the " + values.size()
                        + " values, got " + labels.size());
            }
            for (int i = 0; i < labels.size(); i++) {
                if (labels.get(i).isEmpty() || labels.indexOf(labels.get(i)) != i) {
                    throw new InvalidValueException("labels[" + i + "]", labels.get(i).isEmpty()
                            ? "must not be empty" : "\"" + labels.get(i) + "\" is used twice; labels name values");
                }
            }
            if (labels.isEmpty() != name.isEmpty()) {
                throw new InvalidValueException("name", labels.isEmpty() ? "names the labels, so it needs labels"
                        : "is required with labels");
            }
            if (!name.isEmpty() && !name.matches(NAME)) {
                throw new InvalidValueException("name", "must be a word such as joint (letters, digits, - and _),"
                        + " got \"" + name + "\"");
            }
            family = family == null ? null : family.deepCopy();
        }

        /** One key over a list of values, without labels: the first form of a sweep file. */
        public static Vary of(String key, List<JsonNode> values) {
            return new Vary(List.of(key), values == null ? null : values.stream().map(List::of).toList(), "",
                    List.of(), null);
        }

        @Override
        public List<List<JsonNode>> values() {
            return values.stream().map(SweepSpec::copyOf).toList();
        }

        @Override
        public ObjectNode family() {
            return family == null ? null : family.deepCopy();
        }

        /** The number of values. */
        public int size() {
            return values.size();
        }

        /** Whether the values carry labels. */
        public boolean labelled() {
            return !labels.isEmpty();
        }

        /** The entry as a sweep file gives it: {@code key} or {@code keys}, then name, family, labels, values. */
        ObjectNode toJson() {
            ObjectNode e = JsonNodeFactory.instance.objectNode();
            if (keys.size() == 1) {
                e.put("key", keys.get(0));
            } else {
                ArrayNode k = e.putArray("keys");
                keys.forEach(k::add);
            }
            if (labelled()) {
                e.put("name", name);
            }
            if (family != null) {
                e.set("family", family.deepCopy());
            }
            if (labelled()) {
                ArrayNode l = e.putArray("labels");
                labels.forEach(l::add);
            }
            ArrayNode vs = e.putArray("values");
            for (List<JsonNode> t : values) {
                if (keys.size() == 1) {
                    vs.add(t.get(0).deepCopy());
                } else {
                    ArrayNode tuple = vs.addArray();
                    t.forEach(x -> tuple.add(x.deepCopy()));
                }
            }
            return e;
        }

        /** {@code key} or {@code keys[m]}: where key {@code m} of this entry is written. */
        String keyName(int m) {
            return keys.size() == 1 ? "key" : "keys[" + m + "]";
        }

        /** The segments of key {@code m}'s path. */
        List<String> path(int m) {
            return List.of(keys.get(m).split("\\."));
        }
    }

    private static List<JsonNode> copyOf(List<JsonNode> values) {
        List<JsonNode> copy = new ArrayList<>(values.size());
        for (JsonNode v : values) {
            copy.add(v == null ? null : v.deepCopy());
        }
        return java.util.Collections.unmodifiableList(copy);
    }
}
