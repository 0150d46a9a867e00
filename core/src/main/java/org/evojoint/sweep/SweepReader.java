package org.evojoint.sweep;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.family.Family;
import org.evojoint.family.FamilyGenerator;
import org.evojoint.family.FamilyJoint;
import org.evojoint.family.FamilyReader;
import org.evojoint.family.FamilySpec;
import org.evojoint.io.InputFileException;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.io.JsonObjectReader;

/**
 * Reads sweep files strictly, as {@link org.evojoint.config.ConfigReader} reads configurations: unknown keys,
 * wrong types and bad values are {@link InvalidValueException}s naming the key ({@code vary[1].values}). A
 * {@code base} given as a path is read relative to the sweep file's directory and inlined. The cells'
 * configurations are checked when the sweep is expanded ({@link Sweep#of}).
 */
public final class SweepReader {

    private SweepReader() {
    }

    /** Reads the sweep file {@code path} (a base path in it is relative to the file's directory). */
    public static SweepSpec read(Path path) {
        Path dir = path.toAbsolutePath().getParent();
        return fromJson(Json.readTree(path), dir);
    }

    /** Parses sweep text whose base paths are relative to {@code dir}. */
    public static SweepSpec parse(String json, Path dir) {
        try {
            return fromJson(Json.parse(json), dir);
        } catch (JsonProcessingException e) {
            throw new InvalidValueException("", Json.describe(e));
        }
    }

    public static SweepSpec fromJson(JsonNode root, Path dir) {
        JsonObjectReader top = JsonObjectReader.root(root, "a sweep must be a JSON object");
        String format = top.requiredString("format");
        if (!SweepSpec.FORMAT.equals(format)) {
            throw top.fail("format", "must be \"" + SweepSpec.FORMAT + "\", got \"" + format + "\"");
        }
        long version = top.requiredInteger("version");
        if (version != SweepSpec.VERSION) {
            throw top.fail("version", "must be " + SweepSpec.VERSION + " (the only version this evojoint reads), got "
                    + version);
        }
        String name = top.string("name", "");
        String description = top.string("description", "");
        ObjectNode base = base(top, dir);
        // no vary (or []) is one combination repeated: an experiment run `repeats` times, as Table III's rows are
        List<JsonNode> vary = top.array("vary");
        vary = vary == null ? List.of() : vary;
        List<SweepSpec.Vary> list = new ArrayList<>();
        for (int i = 0; i < vary.size(); i++) {
            list.add(vary(JsonObjectReader.of(vary.get(i), "vary[" + i + "]")));
        }
        int repeats = top.int32("repeats", SweepSpec.DEFAULT_REPEATS);
        long seed = top.integer("seed", 1);
        top.finish();
        return new SweepSpec(name, description, base, list, repeats, seed);
    }

    private static ObjectNode base(JsonObjectReader top, Path dir) {
        JsonNode b = top.value("base");
        if (b == null) {
            throw top.fail("base", "is required: a run configuration object, or the path of a configuration file");
        }
        if (b.isTextual()) {
            Path file = dir == null ? Path.of(b.asText()) : dir.resolve(b.asText());
            JsonNode read;
            try {
                read = Json.readTree(file);
            } catch (InputFileException e) {
                throw top.fail("base", e.getMessage());
            }
            if (!read.isObject()) {
                throw top.fail("base", file + " must hold a JSON object (a run configuration)");
            }
            return (ObjectNode) read;
        }
        if (!b.isObject()) {
            throw top.fail("base", "must be a run configuration object or a file path, got "
                    + JsonObjectReader.describe(b));
        }
        return (ObjectNode) b;
    }

    /** The keys a family's joints set: the limb and its constraint, each a whole configuration section. */
    static final List<String> FAMILY_KEYS = List.of("limb", "constraint");

    private static SweepSpec.Vary vary(JsonObjectReader v) {
        if (v.has("family")) {
            v.allowOnly(List.of("keys", "name", "family", "joints", "labels", "values"));
            return familyEntry(v);
        }
        v.allowOnly(List.of("key", "keys", "name", "labels", "values"));
        return listedEntry(v, keys(v));
    }

    /** {@code {"key", "values"}} or {@code {"keys", "values": [[...], ...]}}, with optional name and labels. */
    private static SweepSpec.Vary listedEntry(JsonObjectReader v, List<String> keys) {
        List<JsonNode> values = v.requiredArray("values");
        List<List<JsonNode>> tuples = new ArrayList<>(values.size());
        for (int i = 0; i < values.size(); i++) {
            JsonNode x = values.get(i);
            if (keys.size() == 1) {
                tuples.add(List.of(x));
            } else if (!x.isArray()) {
                throw v.fail("values[" + i + "]", "must be a list of " + keys.size() + " values, one for each of"
                        + " keys, got " + JsonObjectReader.describe(x));
            } else {
                tuples.add(JsonObjectReader.array(x, v.path("values[" + i + "]")));
            }
        }
        List<String> labels = labels(v);
        String name = v.string("name", labels.isEmpty() ? "" : "label");
        return entry(v, keys, tuples, name, labels, null);
    }

    /**
     * {@code {"family": {...}}} (keys {@code ["limb", "constraint"]}, which {@code keys} may spell out): the family's
     * joints as tuples, labelled by their names. With {@code values} (as {@code sweep.json} records them) the
     * values are read as given and the family is their origin, not generated again.
     */
    private static SweepSpec.Vary familyEntry(JsonObjectReader v) {
        if (v.has("keys") && !keys(v).equals(FAMILY_KEYS)) {
            throw v.fail("keys", "a family sets limb and constraint together: must be [\"limb\", \"constraint\"]");
        }
        FamilySpec spec = FamilyReader.fromJson(v.requiredObject("family"));
        String name = v.string("name", "joint");
        if (v.has("values")) {
            if (v.has("joints")) {
                throw v.fail("joints", "selects joints of a generated family; an entry that lists its values"
                        + " (as sweep.json records one) has already chosen them");
            }
            SweepSpec.Vary recorded = listedEntry(v, FAMILY_KEYS);
            return entry(v, FAMILY_KEYS, recorded.values(), name, recorded.labels(), spec.toJson());
        }
        if (v.has("labels")) {
            throw v.fail("labels", "are the joints' names when the family is generated; give values with them");
        }
        Family family;
        try {
            family = FamilyGenerator.generate(spec);
        } catch (InvalidValueException e) {
            throw v.fail("family", e.getMessage());
        }
        List<FamilyJoint> chosen = v.has("joints") ? chosen(v, family) : family.joints();
        List<List<JsonNode>> tuples = new ArrayList<>();
        List<String> labels = new ArrayList<>();
        for (FamilyJoint j : chosen) {
            tuples.add(List.of(j.limbJson(), j.constraintJson()));
            labels.add(j.name());
        }
        return entry(v, FAMILY_KEYS, tuples, name, labels, spec.toJson());
    }

    /**
     * The family's joints that {@code joints} names, in the family's order (a subset for a study too costly to run
     * on every joint, such as an ablation): each name once, every name a joint of the family.
     */
    private static List<FamilyJoint> chosen(JsonObjectReader v, Family family) {
        List<JsonNode> names = v.requiredArray("joints");
        if (names.isEmpty()) {
            throw v.fail("joints", "must name at least one joint of the family");
        }
        java.util.Set<String> wanted = new java.util.LinkedHashSet<>();
        List<String> known = family.joints().stream().map(FamilyJoint::name).toList();
        for (int i = 0; i < names.size(); i++) {
            String n = JsonObjectReader.string(names.get(i), v.path("joints[" + i + "]"));
            if (!known.contains(n)) {
                throw v.fail("joints[" + i + "]", "\"" + n + "\" is not a joint of this family (its joints are "
                        + known.get(0) + " to " + known.get(known.size() - 1) + "; `evojoint family` lists them)");
            }
            if (!wanted.add(n)) {
                throw v.fail("joints[" + i + "]", "\"" + n + "\" is named twice");
            }
        }
        return family.joints().stream().filter(j -> wanted.contains(j.name())).toList();
    }

    /** {@code key} (one) or {@code keys} (at least two), not both. */
    private static List<String> keys(JsonObjectReader v) {
        if (v.has("key") && v.has("keys")) {
            throw v.fail("keys", "give key (one key) or keys (several set together), not both");
        }
        if (!v.has("keys")) {
            return java.util.Collections.singletonList(v.requiredString("key"));
        }
        List<JsonNode> ks = v.requiredArray("keys");
        if (ks.size() < 2) {
            throw v.fail("keys", "must list at least two keys set together (give key for one), got " + ks.size());
        }
        List<String> out = new ArrayList<>();
        for (int i = 0; i < ks.size(); i++) {
            out.add(JsonObjectReader.string(ks.get(i), v.path("keys[" + i + "]")));
        }
        return out;
    }

    private static List<String> labels(JsonObjectReader v) {
        List<JsonNode> ls = v.array("labels");
        if (ls == null) {
            return List.of();
        }
        List<String> out = new ArrayList<>();
        for (int i = 0; i < ls.size(); i++) {
            out.add(JsonObjectReader.string(ls.get(i), v.path("labels[" + i + "]")));
        }
        return out;
    }

    private static SweepSpec.Vary entry(JsonObjectReader v, List<String> keys, List<List<JsonNode>> values,
                                        String name, List<String> labels, ObjectNode family) {
        try {
            return new SweepSpec.Vary(keys, values, name, labels, family);
        } catch (InvalidValueException e) {
            throw v.fail(e.key(), e.problem());
        }
    }
}
