package org.evojoint.report;

import org.evojoint.config.ConstraintConfig;

/**
 * Issue 9's aim for a family of joints, "half the paper's Table III error on the family's mean": a family-mean
 * endpoint error of 0.010 on cones (Table III's regular row prints 0.0197) and 0.022 on irregular joints, the
 * polygons (its irregular row prints 0.0430), in the Table I budget. They are the targets, not the
 * paper's figures, and the report marks them so (the paper's own are in {@link PaperValues}).
 */
public final class FamilyTargets {

    /** The family-mean endpoint error aimed at on cones, as the issue writes it. */
    public static final String CONE_ENDPOINT = "0.010";
    /** The family-mean endpoint error aimed at on polygons (irregular joints). */
    public static final String POLYGON_ENDPOINT = "0.022";
    /** Where the targets come from, as the report names them. */
    public static final String SOURCE = "issue 9 target";

    private FamilyTargets() {
    }

    /** The endpoint target of a kind of joint. */
    public static String endpoint(ConstraintConfig.Shape kind) {
        return kind == ConstraintConfig.Shape.CONE ? CONE_ENDPOINT : POLYGON_ENDPOINT;
    }
}
