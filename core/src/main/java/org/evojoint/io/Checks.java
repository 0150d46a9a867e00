package org.evojoint.io;

import java.util.Collection;

/**
 * The range checks of values that validate themselves, with the project's one-line messages naming the dotted key
 * ({@code evolution.population: must be an integer in [2, 100000], got 1}). Each returns its value, so a compact
 * constructor reads as a list of rules.
 */
public final class Checks {

    private Checks() {
    }

    /** {@code n} in {@code [min, max]}. */
    public static int intIn(String key, int n, int min, int max) {
        if (n < min || n > max) {
            throw new InvalidValueException(key, "must be an integer in [" + min + ", " + max + "], got " + n);
        }
        return n;
    }

    /** {@code d} in {@code [min, max]} (NaN is not). */
    public static double numberIn(String key, double d, double min, double max) {
        return numberIn(key, d, min, max, true, true);
    }

    /** {@code d} in the interval from {@code min} to {@code max}, each end included or not (NaN is in none). */
    public static double numberIn(String key, double d, double min, double max, boolean minInclusive,
                                  boolean maxInclusive) {
        boolean ok = (minInclusive ? d >= min : d > min) && (maxInclusive ? d <= max : d < max);
        if (!ok) {
            throw new InvalidValueException(key, "must be in " + (minInclusive ? "[" : "(") + format(min) + ", "
                    + format(max) + (maxInclusive ? "]" : ")") + ", got " + format(d));
        }
        return d;
    }

    /** {@code value}, which must be present. */
    public static <T> T present(String key, T value) {
        if (value == null) {
            throw new InvalidValueException(key, "is required");
        }
        return value;
    }

    /** Every element of {@code values} present. */
    public static <T extends Collection<?>> T allPresent(String key, T values) {
        present(key, values);
        int i = 0;
        for (Object v : values) {
            present(key + "[" + i++ + "]", v);
        }
        return values;
    }

    /** Fails with {@code problem} at {@code key} unless {@code condition}. */
    public static void require(boolean condition, String key, String problem) {
        if (!condition) {
            throw new InvalidValueException(key, problem);
        }
    }

    /** A number as messages show it: integral values without a fraction, others in full precision. */
    public static String format(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return Double.toString(d);
    }
}
