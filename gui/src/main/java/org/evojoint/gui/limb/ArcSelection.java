package org.evojoint.gui.limb;

/** Which test patterns the view draws correction arcs for. */
public enum ArcSelection {
    /** No arcs. */
    NONE("no arcs"),
    /** Every invalid test pattern. */
    ALL("all patterns"),
    /** The patterns with the largest network error. */
    WORST("the worst"),
    /** The pattern picked by a click. */
    PICKED("picked pattern");

    private final String text;

    ArcSelection(String text) {
        this.text = text;
    }

    /** The words a choice box shows. */
    @Override
    public String toString() {
        return text;
    }
}
