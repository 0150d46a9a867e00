package org.evojoint.correction;

import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Steepness;
import org.evojoint.dataset.PatternSet;

/**
 * Which patterns of a set lie where the exact correction of a joint is steep or jumps ({@link Steepness}, at its
 * default distance), by their input orientation's limb direction: the patterns no continuous network can follow,
 * whose errors {@code eval} and the report show apart.
 */
public final class SteepPatterns {

    private SteepPatterns() {
    }

    /** Per pattern of {@code set}, whether {@code joint}'s exact correction is steep at its limb direction. */
    public static boolean[] of(Joint joint, PatternSet set) {
        double delta = Math.toRadians(Steepness.DEFAULT_DELTA_DEG);
        boolean[] steep = new boolean[set.size()];
        for (int i = 0; i < steep.length; i++) {
            steep[i] = Steepness.steep(joint.constraint(), set.input(i).rotate(joint.limb().restDirection()), delta);
        }
        return steep;
    }
}
