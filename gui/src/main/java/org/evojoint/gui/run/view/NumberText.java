package org.evojoint.gui.run.view;

import java.math.BigDecimal;
import java.math.MathContext;
import java.util.Locale;

/** How the run view writes numbers: four significant digits, and errors (which span decades) in scientific form. */
final class NumberText {

    private static final MathContext FOUR = new MathContext(4);

    private NumberText() {
    }

    /**
     * Four significant digits without an exponent for 0.001 to 1e6 ("0.8123", "0.8220", "12.35"), zero as "0", else
     * as {@link #scientific}. Trailing zeros are kept, so that a column of them lines up.
     */
    static String significant(double x) {
        if (!Double.isFinite(x)) {
            return Double.toString(x);
        }
        double a = Math.abs(x);
        if (a == 0) {
            return "0";
        }
        if (a < 1e-3 || a >= 1e6) {
            return scientific(x);
        }
        return new BigDecimal(x).round(FOUR).toPlainString();
    }

    /** Four significant digits with an exponent: "1.234e-04". */
    static String scientific(double x) {
        if (!Double.isFinite(x)) {
            return Double.toString(x);
        }
        return String.format(Locale.ROOT, "%.3e", x);
    }

    /** A decade's label: "10³", "10⁻²", "1" for 10⁰. */
    static String decade(int k) {
        if (k == 0) {
            return "1";
        }
        StringBuilder b = new StringBuilder("10");
        for (char c : Integer.toString(k).toCharArray()) {
            b.append(c == '-' ? '\u207B' : SUPERSCRIPT_DIGITS.charAt(c - '0'));
        }
        return b.toString();
    }

    /**
     * The exponent {@code k} of a {@link #decade} label ({@code "1"} is 0, {@code "10⁻⁴"} is -4); null for the
     * empty label of a tick between decades.
     *
     * @throws IllegalArgumentException when {@code label} is no decade label
     */
    static Integer decadeExponent(String label) {
        if (label.isEmpty()) {
            return null;
        }
        if (label.equals("1")) {
            return 0;
        }
        if (!label.startsWith("10") || label.length() < 3) {
            throw new IllegalArgumentException("not a decade label: \"" + label + "\"");
        }
        StringBuilder digits = new StringBuilder();
        for (char c : label.substring(2).toCharArray()) {
            int d = SUPERSCRIPT_DIGITS.indexOf(c);
            if (c == '\u207B' && digits.length() == 0) {
                digits.append('-');
            } else if (d >= 0) {
                digits.append((char) ('0' + d));
            } else {
                throw new IllegalArgumentException("not a decade label: \"" + label + "\"");
            }
        }
        return Integer.parseInt(digits.toString());
    }

    private static final String SUPERSCRIPT_DIGITS = "\u2070\u00B9\u00B2\u00B3\u2074\u2075\u2076\u2077\u2078\u2079";
}
