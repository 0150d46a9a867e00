package org.evojoint.sweep;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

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

    private static SweepSpec.Vary vary(JsonObjectReader v) {
        String key = v.requiredString("key");
        List<JsonNode> values = v.requiredArray("values");
        v.finish();
        try {
            return new SweepSpec.Vary(key, values);
        } catch (InvalidValueException e) {
            throw v.fail(e.key(), e.problem());
        }
    }
}
