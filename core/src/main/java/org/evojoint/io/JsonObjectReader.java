package org.evojoint.io;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.OptionalDouble;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.JsonNodeType;

/**
 * A JSON object read strictly, as configuration and net files are: every read names its key; a value of the
 * wrong type is an {@link InvalidValueException} naming the full dotted path ({@code evolution.population},
 * {@code nodes[3].bias}); {@link #finish()} rejects keys nobody asked for (and {@link #allowOnly} keys outside a
 * fixed set), so a misspelt key is an error instead of a silently ignored setting. JSON {@code null} reads as
 * absent.
 *
 * <p>It checks types only (and that numbers are finite and integers integral); ranges belong to the values that
 * are built from what it reads. The static methods check single values, such as the elements of an array.
 */
public final class JsonObjectReader {

    private final JsonNode node;
    private final String path;
    private final Set<String> known = new LinkedHashSet<>();

    private JsonObjectReader(JsonNode node, String path) {
        this.node = node;
        this.path = path;
    }

    /** The document's root object; anything else fails with {@code notAnObject} (a whole sentence). */
    public static JsonObjectReader root(JsonNode node, String notAnObject) {
        if (node == null || !node.isObject()) {
            throw new InvalidValueException("", notAnObject);
        }
        return new JsonObjectReader(node, "");
    }

    /** {@code node}, which must be an object, read as the value at {@code path}. */
    public static JsonObjectReader of(JsonNode node, String path) {
        if (node == null || !node.isObject()) {
            throw new InvalidValueException(path, "must be an object, got " + describe(node));
        }
        return new JsonObjectReader(node, path);
    }

    /** The dotted path of this object ({@code ""} for the root). */
    public String path() {
        return path;
    }

    /** The dotted path of {@code key} in this object. */
    public String path(String key) {
        return path.isEmpty() ? key : path + "." + key;
    }

    /** An error at {@code key} of this object. */
    public InvalidValueException fail(String key, String problem) {
        return new InvalidValueException(path(key), problem);
    }

    /** An error at this object itself ({@code nodes[5]: node id 4 is used twice}). */
    public InvalidValueException fail(String problem) {
        return new InvalidValueException(path, problem);
    }

    /** Whether {@code key} is present and not null. */
    public boolean has(String key) {
        return value(key) != null;
    }

    /** The raw value of {@code key}, or null when absent or null; the key counts as known. */
    public JsonNode value(String key) {
        known.add(key);
        JsonNode v = node.get(key);
        return v == null || v.isNull() ? null : v;
    }

    private JsonNode required(String key) {
        JsonNode v = value(key);
        if (v == null) {
            throw fail(key, "is required");
        }
        return v;
    }

    /** The nested object {@code key}; an absent key reads as an empty object, so defaults apply. */
    public JsonObjectReader object(String key) {
        JsonNode v = value(key);
        return v == null ? new JsonObjectReader(JsonNodeFactory.instance.objectNode(), path(key)) : of(v, path(key));
    }

    public JsonObjectReader requiredObject(String key) {
        return of(required(key), path(key));
    }

    public String string(String key, String def) {
        JsonNode v = value(key);
        return v == null ? def : string(v, path(key));
    }

    public String requiredString(String key) {
        return string(required(key), path(key));
    }

    /** A finite number. */
    public double number(String key, double def) {
        JsonNode v = value(key);
        return v == null ? def : number(v, path(key));
    }

    public double requiredNumber(String key) {
        return number(required(key), path(key));
    }

    /** A finite number, or empty when absent. */
    public OptionalDouble optionalNumber(String key) {
        JsonNode v = value(key);
        return v == null ? OptionalDouble.empty() : OptionalDouble.of(number(v, path(key)));
    }

    /** A 64-bit integer (an integral number such as {@code 1e3} counts). */
    public long integer(String key, long def) {
        JsonNode v = value(key);
        return v == null ? def : integer(v, path(key));
    }

    public long requiredInteger(String key) {
        return integer(required(key), path(key));
    }

    /** A 32-bit integer. */
    public int int32(String key, int def) {
        JsonNode v = value(key);
        return v == null ? def : int32(v, path(key));
    }

    public int requiredInt32(String key) {
        return int32(required(key), path(key));
    }

    public boolean bool(String key, boolean def) {
        JsonNode v = value(key);
        if (v == null) {
            return def;
        }
        if (!v.isBoolean()) {
            throw fail(key, "must be true or false, got " + describe(v));
        }
        return v.asBoolean();
    }

    /** The constant of {@code type} whose label is the string at {@code key}; {@code def} when absent. */
    public <E extends Enum<E> & Labeled> E choice(String key, E def, Class<E> type) {
        JsonNode v = value(key);
        return v == null ? def : choice(v, path(key), type);
    }

    public <E extends Enum<E> & Labeled> E requiredChoice(String key, Class<E> type) {
        JsonNode v = value(key);
        if (v == null) {
            throw fail(key, "is required (" + quotedLabels(type) + ")");
        }
        return choice(v, path(key), type);
    }

    /** An array of labels of {@code type}, in order (repeats and emptiness are for the caller); null when absent. */
    public <E extends Enum<E> & Labeled> List<E> choices(String key, Class<E> type) {
        List<JsonNode> v = array(key);
        if (v == null) {
            return null;
        }
        List<E> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            out.add(choice(v.get(i), path(key) + "[" + i + "]", type));
        }
        return out;
    }

    /** The elements of the array at {@code key}; null when absent. */
    public List<JsonNode> array(String key) {
        JsonNode v = value(key);
        return v == null ? null : array(v, path(key));
    }

    public List<JsonNode> requiredArray(String key) {
        return array(required(key), path(key));
    }

    /** The array at {@code key}, whose elements must all be objects, each read at {@code key[i]}. */
    public List<JsonObjectReader> objects(String key) {
        List<JsonNode> v = requiredArray(key);
        List<JsonObjectReader> out = new ArrayList<>(v.size());
        for (int i = 0; i < v.size(); i++) {
            out.add(of(v.get(i), path(key) + "[" + i + "]"));
        }
        return out;
    }

    /** Rejects keys of this object that no read asked for, listing the keys asked for. */
    public void finish() {
        rejectOutside(known);
    }

    /** Rejects keys of this object outside {@code allowed}, listing them in the given order. */
    public void allowOnly(Collection<String> allowed) {
        rejectOutside(allowed);
    }

    private void rejectOutside(Collection<String> allowed) {
        for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            if (!allowed.contains(k)) {
                throw fail(k, "unknown key (allowed here: " + String.join(", ", allowed) + ")");
            }
        }
    }

    // single values, at a given path

    public static String string(JsonNode v, String where) {
        if (v == null || !v.isTextual()) {
            throw new InvalidValueException(where, "must be a string, got " + describe(v));
        }
        return v.asText();
    }

    /** A finite number. */
    public static double number(JsonNode v, String where) {
        if (v == null || !v.isNumber()) {
            throw new InvalidValueException(where, "must be a number, got " + describe(v));
        }
        double d = v.asDouble();
        if (!Double.isFinite(d)) {
            throw new InvalidValueException(where, "must be a finite number, got " + v.asText());
        }
        return d;
    }

    /** A 64-bit integer; integral doubles below 2^53 in magnitude (such as {@code 1e3}) count. */
    public static long integer(JsonNode v, String where) {
        if (v == null || !v.isNumber()) {
            throw new InvalidValueException(where, "must be an integer, got " + describe(v));
        }
        if (v.isIntegralNumber()) {
            if (!v.canConvertToLong()) {
                boolean negative = v.bigIntegerValue().signum() < 0;
                throw new InvalidValueException(where, (negative ? "is too small" : "is too large")
                        + ": must be an integer in [" + Long.MIN_VALUE + ", " + Long.MAX_VALUE + "], got "
                        + v.asText());
            }
            return v.asLong();
        }
        double d = v.asDouble();
        if (d != Math.rint(d) || !(Math.abs(d) < 0x1p53)) {
            throw new InvalidValueException(where, "must be an integer, got " + v.asText());
        }
        return (long) d;
    }

    /** A 32-bit integer. */
    public static int int32(JsonNode v, String where) {
        long n = integer(v, where);
        if (n != (int) n) {
            throw new InvalidValueException(where, (n < 0 ? "is too small" : "is too large") + ", got " + n);
        }
        return (int) n;
    }

    public static <E extends Enum<E> & Labeled> E choice(JsonNode v, String where, Class<E> type) {
        if (v == null || !v.isTextual()) {
            throw new InvalidValueException(where, "must be a string (" + quotedLabels(type) + "), got "
                    + describe(v));
        }
        E e = Labeled.fromLabel(type, v.asText());
        if (e == null) {
            throw new InvalidValueException(where, "must be one of " + String.join(", ",
                    Labeled.labels(type.getEnumConstants())) + ", got \"" + v.asText() + "\"");
        }
        return e;
    }

    public static List<JsonNode> array(JsonNode v, String where) {
        if (v == null || !v.isArray()) {
            throw new InvalidValueException(where, "must be an array, got " + describe(v));
        }
        List<JsonNode> out = new ArrayList<>(v.size());
        v.forEach(out::add);
        return out;
    }

    private static <E extends Enum<E> & Labeled> String quotedLabels(Class<E> type) {
        List<String> quoted = new ArrayList<>();
        for (String l : Labeled.labels(type.getEnumConstants())) {
            quoted.add("\"" + l + "\"");
        }
        return quoted.size() == 2 ? quoted.get(0) + " or " + quoted.get(1) : String.join(", ", quoted);
    }

    /** A value as messages show it: strings quoted, containers by kind. */
    public static String describe(JsonNode v) {
        if (v == null) {
            return "nothing";
        }
        JsonNodeType t = v.getNodeType();
        switch (t) {
            case STRING: return "the string \"" + TextInput.abbreviate(v.asText()) + "\"";
            case NUMBER: return v.asText();
            case BOOLEAN: return v.asText();
            case ARRAY: return "an array";
            case OBJECT: return "an object";
            default: return t.name().toLowerCase(Locale.ROOT);
        }
    }
}
