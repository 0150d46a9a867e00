package org.evojoint.io;

import java.util.ArrayList;
import java.util.List;

/**
 * A constant of a closed set that files spell by a label ({@code "irprop+"}, {@code "fan-in"}). Readers find
 * constants by label and list the allowed labels in their messages from the constants themselves, never from a
 * hand-written list.
 */
public interface Labeled {

    /** The name used in configuration and net files. */
    String label();

    /** The labels of {@code values}, in their order. */
    static List<String> labels(Labeled[] values) {
        List<String> out = new ArrayList<>(values.length);
        for (Labeled v : values) {
            out.add(v.label());
        }
        return List.copyOf(out);
    }

    /** The constant of {@code type} labelled {@code label}, or null. */
    static <E extends Enum<E> & Labeled> E fromLabel(Class<E> type, String label) {
        for (E e : type.getEnumConstants()) {
            if (e.label().equals(label)) {
                return e;
            }
        }
        return null;
    }
}
