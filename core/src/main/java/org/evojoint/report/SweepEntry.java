package org.evojoint.report;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.io.InputFileException;

/**
 * One entry of a sweep's {@code vary}, as {@code sweep.json} records it (docs/sweeps.md): its keys (one, or several
 * set together), how many values it has, and for a labelled entry what the labels are called and the labels
 * themselves; whether its values were generated from a family of joints. The report shows a labelled entry's
 * values by their labels ({@code joint=p01-concave-9v-Y}) and reports a family over its labels. Immutable.
 *
 * @param keys   the entry's keys, in order
 * @param size   the number of its values
 * @param name   what its labels are called ({@code joint}); empty when it has none
 * @param labels one label per value, or none
 * @param family whether {@code sweep.json} records a family the values were generated from
 */
public record SweepEntry(List<String> keys, int size, String name, List<String> labels, boolean family) {

    public SweepEntry {
        keys = List.copyOf(keys);
        labels = List.copyOf(labels);
        if (keys.isEmpty() || size < 1) {
            throw new IllegalArgumentException("an entry needs a key and a value");
        }
        if (!labels.isEmpty() && labels.size() != size) {
            throw new IllegalArgumentException("an entry of " + size + " values has " + labels.size() + " labels");
        }
    }

    /** Whether the entry labels its values. */
    public boolean labelled() {
        return !labels.isEmpty();
    }

    /**
     * The entries of {@code sweep}, the parsed {@code sweep.json} of {@code file}; refuses an entry that names no
     * key or no values, or whose labels do not match its values, in one line naming it.
     */
    static List<SweepEntry> read(JsonNode sweep, Path file) {
        JsonNode vary = sweep.path("vary");
        List<SweepEntry> out = new ArrayList<>();
        for (int i = 0; i < vary.size(); i++) {
            JsonNode e = vary.get(i);
            String where = "vary[" + i + "]";
            List<String> keys = new ArrayList<>();
            if (e.path("key").isTextual()) {
                keys.add(e.get("key").asText());
            } else {
                e.path("keys").forEach(k -> keys.add(k.asText()));
            }
            JsonNode values = e.path("values");
            if (keys.isEmpty() || !values.isArray() || values.isEmpty()) {
                throw new InputFileException(file, where + ": must name its keys and list its values");
            }
            List<String> labels = new ArrayList<>();
            e.path("labels").forEach(l -> labels.add(l.asText()));
            if (!labels.isEmpty() && labels.size() != values.size()) {
                throw new InputFileException(file, where + ".labels: " + labels.size() + " labels for "
                        + values.size() + " values");
            }
            out.add(new SweepEntry(keys, values.size(), labels.isEmpty() ? "" : e.path("name").asText("label"),
                    labels, e.has("family")));
        }
        return out;
    }
}
