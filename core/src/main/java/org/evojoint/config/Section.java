package org.evojoint.config;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeType;

import org.evojoint.quaternion.Vec3;

/**
 * A JSON object being read as one configuration section. Every read names its key; values of the wrong type
 * or out of range raise a {@link ConfigException} naming the full dotted path; {@link #finish()} rejects keys
 * nobody asked for, so a misspelt key is an error instead of a silently ignored setting.
 */
final class Section {

    private final JsonNode node;
    private final String path;
    private final Set<String> known = new LinkedHashSet<>();

    private Section(JsonNode node, String path) {
        this.node = node;
        this.path = path;
    }

    static Section root(JsonNode node) {
        if (node == null || !node.isObject()) {
            throw new ConfigException("", "the configuration must be a JSON object");
        }
        return new Section(node, "");
    }

    String path(String key) {
        return path.isEmpty() ? key : path + "." + key;
    }

    boolean has(String key) {
        known.add(key);
        JsonNode v = node.get(key);
        return v != null && !v.isNull();
    }

    private JsonNode get(String key) {
        known.add(key);
        JsonNode v = node.get(key);
        return v == null || v.isNull() ? null : v;
    }

    /** The nested object {@code key}; an absent key reads as an empty section, so defaults apply. */
    Section section(String key) {
        JsonNode v = get(key);
        if (v == null) {
            return new Section(com.fasterxml.jackson.databind.node.JsonNodeFactory.instance.objectNode(), path(key));
        }
        if (!v.isObject()) {
            throw new ConfigException(path(key), "must be an object, got " + describe(v));
        }
        return new Section(v, path(key));
    }

    String string(String key, String def) {
        JsonNode v = get(key);
        if (v == null) {
            return def;
        }
        if (!v.isTextual()) {
            throw new ConfigException(path(key), "must be a string, got " + describe(v));
        }
        return v.asText();
    }

    String requiredString(String key) {
        String s = string(key, null);
        if (s == null) {
            throw new ConfigException(path(key), "is required");
        }
        return s;
    }

    /** A string that must be one of {@code allowed}. */
    String choice(String key, String def, List<String> allowed) {
        String s = string(key, def);
        if (s != null && !allowed.contains(s)) {
            throw new ConfigException(path(key), "must be one of " + String.join(", ", allowed) + ", got \"" + s + "\"");
        }
        return s;
    }

    double number(String key, double def, double min, double max) {
        JsonNode v = get(key);
        return v == null ? def : checkRange(key, toDouble(key, v), min, max, true, true);
    }

    double requiredNumber(String key, double min, double max, boolean minInclusive, boolean maxInclusive) {
        JsonNode v = get(key);
        if (v == null) {
            throw new ConfigException(path(key), "is required");
        }
        return checkRange(key, toDouble(key, v), min, max, minInclusive, maxInclusive);
    }

    /** An optional number: NaN when absent. */
    double optionalNumber(String key, double min, double max) {
        JsonNode v = get(key);
        return v == null ? Double.NaN : checkRange(key, toDouble(key, v), min, max, true, true);
    }

    private double toDouble(String key, JsonNode v) {
        if (!v.isNumber()) {
            throw new ConfigException(path(key), "must be a number, got " + describe(v));
        }
        double d = v.asDouble();
        if (!Double.isFinite(d)) {
            throw new ConfigException(path(key), "must be a finite number");
        }
        return d;
    }

    private double checkRange(String key, double d, double min, double max, boolean minInc, boolean maxInc) {
        boolean ok = (minInc ? d >= min : d > min) && (maxInc ? d <= max : d < max);
        if (!ok) {
            throw new ConfigException(path(key), "must be in " + (minInc ? "[" : "(") + fmt(min) + ", " + fmt(max)
                    + (maxInc ? "]" : ")") + ", got " + fmt(d));
        }
        return d;
    }

    long integer(String key, long def, long min, long max) {
        JsonNode v = get(key);
        if (v == null) {
            return def;
        }
        if (!v.isIntegralNumber() && !(v.isNumber() && v.asDouble() == Math.rint(v.asDouble())
                && Math.abs(v.asDouble()) < 0x1p53)) {
            throw new ConfigException(path(key), "must be an integer, got " + describe(v));
        }
        if (v.isIntegralNumber() && !v.canConvertToLong()) {
            throw new ConfigException(path(key), "is too large, got " + v.asText());
        }
        long n = v.isIntegralNumber() ? v.asLong() : (long) v.asDouble();
        if (n < min || n > max) {
            throw new ConfigException(path(key), "must be an integer in [" + min + ", " + max + "], got " + n);
        }
        return n;
    }

    boolean bool(String key, boolean def) {
        JsonNode v = get(key);
        if (v == null) {
            return def;
        }
        if (!v.isBoolean()) {
            throw new ConfigException(path(key), "must be true or false, got " + describe(v));
        }
        return v.asBoolean();
    }

    /** A direction: {@code "X"}, {@code "Y"}, {@code "Z"} or a non-zero {@code [x, y, z]}, normalised. */
    Vec3 direction(String key, Vec3 def) {
        JsonNode v = get(key);
        return v == null ? def : toDirection(path(key), v);
    }

    Vec3 requiredDirection(String key) {
        JsonNode v = get(key);
        if (v == null) {
            throw new ConfigException(path(key), "is required");
        }
        return toDirection(path(key), v);
    }

    /** A non-empty list of directions given as vectors or axis names. */
    List<Vec3> requiredDirections(String key) {
        JsonNode v = get(key);
        if (v == null) {
            throw new ConfigException(path(key), "is required");
        }
        if (!v.isArray()) {
            throw new ConfigException(path(key), "must be an array of [x, y, z] directions, got " + describe(v));
        }
        List<Vec3> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            out.add(toDirection(path(key) + "[" + i + "]", v.get(i)));
        }
        return out;
    }

    /** An array of exactly two numbers {@code [lo, hi]} with {@code min <= lo <= hi <= max}, or null. */
    double[] range(String key, double min, double max) {
        JsonNode v = get(key);
        if (v == null) {
            return null;
        }
        if (!v.isArray() || v.size() != 2 || !v.get(0).isNumber() || !v.get(1).isNumber()) {
            throw new ConfigException(path(key), "must be an array of two numbers [min, max], got " + describe(v));
        }
        double lo = v.get(0).asDouble(), hi = v.get(1).asDouble();
        if (!(lo >= min && hi <= max && lo <= hi)) {
            throw new ConfigException(path(key), "must satisfy " + fmt(min) + " <= min <= max <= " + fmt(max)
                    + ", got [" + fmt(lo) + ", " + fmt(hi) + "]");
        }
        return new double[] {lo, hi};
    }

    /** A list of strings each of which must be one of {@code allowed}; null when absent. */
    List<String> choices(String key, List<String> allowed) {
        JsonNode v = get(key);
        if (v == null) {
            return null;
        }
        if (!v.isArray() || v.isEmpty()) {
            throw new ConfigException(path(key), "must be a non-empty array of strings, got " + describe(v));
        }
        List<String> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            JsonNode e = v.get(i);
            if (!e.isTextual() || !allowed.contains(e.asText())) {
                throw new ConfigException(path(key) + "[" + i + "]", "must be one of " + String.join(", ", allowed)
                        + ", got " + describe(e));
            }
            if (out.contains(e.asText())) {
                throw new ConfigException(path(key) + "[" + i + "]", "repeats \"" + e.asText() + "\"");
            }
            out.add(e.asText());
        }
        return out;
    }

    private static Vec3 toDirection(String where, JsonNode v) {
        if (v.isTextual()) {
            try {
                return Vec3.axis(v.asText());
            } catch (IllegalArgumentException e) {
                throw new ConfigException(where, "must be \"X\", \"Y\", \"Z\" or [x, y, z], got \"" + v.asText() + "\"");
            }
        }
        if (!v.isArray() || v.size() != 3) {
            throw new ConfigException(where, "must be \"X\", \"Y\", \"Z\" or [x, y, z], got " + describe(v));
        }
        double[] c = new double[3];
        for (int i = 0; i < 3; i++) {
            if (!v.get(i).isNumber() || !Double.isFinite(v.get(i).asDouble())) {
                throw new ConfigException(where, "components must be finite numbers, got " + describe(v.get(i)));
            }
            c[i] = v.get(i).asDouble();
        }
        Vec3 d = new Vec3(c[0], c[1], c[2]);
        if (Double.isInfinite(d.norm())) { // the squared length overflows: scaling down keeps the direction
            double m = Math.max(Math.abs(c[0]), Math.max(Math.abs(c[1]), Math.abs(c[2])));
            d = new Vec3(c[0] / m, c[1] / m, c[2] / m);
        }
        if (d.norm() < 1e-12) {
            throw new ConfigException(where, "must be a non-zero vector, got " + d);
        }
        return d.normalize();
    }

    /** Rejects keys of this section that no reader asked for. */
    void finish() {
        List<String> unknown = new ArrayList<>();
        for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            if (!known.contains(k)) {
                unknown.add(k);
            }
        }
        if (!unknown.isEmpty()) {
            throw new ConfigException(path(unknown.get(0)), "unknown key (allowed here: " + String.join(", ", known) + ")");
        }
    }

    static String describe(JsonNode v) {
        JsonNodeType t = v.getNodeType();
        switch (t) {
            case STRING: return "the string \"" + v.asText() + "\"";
            case NUMBER: return v.asText();
            case BOOLEAN: return v.asText();
            case ARRAY: return "an array";
            case OBJECT: return "an object";
            default: return t.name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    static String fmt(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return Double.toString(d);
    }
}
