package org.evojoint.gui.setup;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.TextNode;

import org.evojoint.config.ConfigException;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.io.JsonObjectReader;
import org.evojoint.quaternion.Vec3;

/**
 * What a form field's text means as the value of a configuration key, read the way the CLI reads that value in a
 * file: the text is taken as the JSON the user would have written there ({@code 1e3} is an integer, {@code abc} is
 * the string "abc"), so a wrong entry gets the CLI's message for that key
 * ({@code dataset.train: must be an integer, got the string "abc"}). Ranges are not checked here: core's values
 * check them once the text is a number.
 */
public final class TextValues {

    private TextValues() {
    }

    /** A 32-bit integer. @throws InvalidValueException naming {@code key} */
    public static int int32(String key, String text) {
        return JsonObjectReader.int32(json(text), key);
    }

    /** A 64-bit integer. @throws InvalidValueException naming {@code key} */
    public static long integer(String key, String text) {
        return JsonObjectReader.integer(json(text), key);
    }

    /** A finite number. @throws InvalidValueException naming {@code key} */
    public static double number(String key, String text) {
        return JsonObjectReader.number(json(text), key);
    }

    /** A finite number, or null for a blank text or {@code null}: the key's default. */
    public static Double optionalNumber(String key, String text) {
        String t = text == null ? "" : text.strip();
        return t.isEmpty() || t.equals("null") ? null : number(key, t);
    }

    /**
     * A vector from the texts of its three components, not normalised (a zero vector is core's to refuse).
     *
     * @throws InvalidValueException naming {@code key}, worded as the reader words a bad component of a direction
     */
    public static Vec3 vector(String key, String x, String y, String z) {
        return new Vec3(component(key, x), component(key, y), component(key, z));
    }

    /**
     * A number as a field shows it, reading back as the same double: integral values without a fraction, others
     * in the shortest decimal form ({@code 0.000001} rather than {@code 1.0E-6}).
     */
    public static String format(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        if (!Double.isFinite(d)) {
            return Double.toString(d);
        }
        return new java.math.BigDecimal(Double.toString(d)).stripTrailingZeros().toString();
    }

    /**
     * A number shortened for a narrow field or cell (six significant digits), for components of unit vectors
     * whose full digits do not fit; the field commits it only when the user changes it, so nothing is lost.
     */
    public static String formatShort(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        if (!Double.isFinite(d)) {
            return Double.toString(d);
        }
        java.math.BigDecimal b = new java.math.BigDecimal(d).round(new java.math.MathContext(6));
        return b.stripTrailingZeros().toPlainString();
    }

    private static double component(String key, String text) {
        JsonNode v = json(text);
        if (!v.isNumber() || !Double.isFinite(v.asDouble())) {
            throw new ConfigException(key, "components must be finite numbers, got " + JsonObjectReader.describe(v));
        }
        return v.asDouble();
    }

    /** The text as a JSON value, or as a string when it is not one. */
    private static JsonNode json(String text) {
        String t = text == null ? "" : text.strip();
        try {
            JsonNode v = Json.parse(t);
            return v == null || v.isMissingNode() ? TextNode.valueOf(t) : v;
        } catch (JsonProcessingException | RuntimeException e) {
            return TextNode.valueOf(t);
        }
    }
}
