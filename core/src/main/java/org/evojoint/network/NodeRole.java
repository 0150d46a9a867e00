package org.evojoint.network;

/** The role of a node in a network. */
public enum NodeRole {
    INPUT("input"), HIDDEN("hidden"), OUTPUT("output");

    private final String label;

    NodeRole(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }

    public static NodeRole fromLabel(String label) {
        for (NodeRole r : values()) {
            if (r.label.equals(label)) {
                return r;
            }
        }
        return null;
    }
}
