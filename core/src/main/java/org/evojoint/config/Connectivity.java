package org.evojoint.config;

import java.util.List;

import org.evojoint.io.Labeled;

/** Which links a genome can express ({@code evolution.connectivity}). */
public enum Connectivity implements Labeled {
    /** Every forward link: from each input and hidden node to every later hidden and output node. */
    GMLP("gmlp"),
    /** Links between adjacent layers only. */
    LAYERED("layered");

    private final String label;

    Connectivity(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static Connectivity fromLabel(String label) {
        return Labeled.fromLabel(Connectivity.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }
}
