package org.evojoint.network;

import java.util.List;

import org.evojoint.io.Labeled;

/** The role of a node in a network. */
public enum NodeRole implements Labeled {
    INPUT("input"), HIDDEN("hidden"), OUTPUT("output");

    private final String label;

    NodeRole(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static NodeRole fromLabel(String label) {
        return Labeled.fromLabel(NodeRole.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
