package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;

/**
 * Which of the two quaternions {@code q'}, {@code -q'} of a pattern's corrected orientation its target stands for
 * ({@code dataset.targetHemisphere}): the network is trained so that applying its output to the input gives that
 * quaternion. Both choices are the same rotation, so the correction a network applies is the same; what changes
 * is the function in quaternion space the network has to learn (docs/paper-datasets.md, fact (e)).
 *
 * <p>With {@code k} the minimal correction of the input {@code q} (the identity when {@code q} is valid) and
 * {@code q' = k q}:
 * <ul>
 *   <li>{@link #INPUT}: the target is on the input's side, {@code <q', q> = k.w >= 0}; target {@code correction}
 *       is {@code k}, {@code corrected} is {@code q'}. The closer of the two boundaries to {@code q}: the paper's
 *       ambiguous construction that "did not train successfully" (section 3.2) when the inputs lie on both
 *       sides.</li>
 *   <li>{@link #CANONICAL}: the corrected orientation is represented with {@code w >= 0} (as
 *       {@link org.evojoint.quaternion.Quaternion#canonical()} puts it: when {@code w = 0}, the first non-zero
 *       component positive), {@code c = +-q'}; target {@code corrected} is {@code c}, {@code correction} is
 *       {@code c q* = +-k}: {@code -k} when {@code q'} has {@code w < 0}, and exactly {@code -1} for a valid
 *       input with {@code w < 0}. Every input, from either side, is corrected to the one sheet: the paper's
 *       fix.</li>
 * </ul>
 * For inputs on the side {@code w > 0} whose corrected orientation has {@code w > 0} too, both give the same
 * target. Target {@code endpoint} is a direction, not a quaternion: it is always {@link #INPUT}, and
 * {@link DatasetSpec} and the net file refuse it with {@link #CANONICAL}.
 */
public enum TargetHemisphere implements Labeled {
    /** The corrected orientation on the input's side of the hypersphere (the default, as before the key). */
    INPUT("input"),
    /** The corrected orientation with {@code w >= 0}, whichever side the input is on. */
    CANONICAL("canonical");

    private final String label;

    TargetHemisphere(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    public static TargetHemisphere fromLabel(String label) {
        return Labeled.fromLabel(TargetHemisphere.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }

    /**
     * The sign (1 or -1) that puts the corrected orientation {@code c[off..off+3]}, computed on the input's side,
     * on this hemisphere: always 1 for {@link #INPUT}; for {@link #CANONICAL}, -1 exactly when {@code c} is not
     * canonical (its first non-zero component, from {@code w}, is negative).
     */
    public double sign(double[] c, int off) {
        if (this == INPUT) {
            return 1;
        }
        double first = c[off] != 0 ? c[off] : c[off + 1] != 0 ? c[off + 1] : c[off + 2] != 0 ? c[off + 2] : c[off + 3];
        return first < 0 ? -1 : 1;
    }
}
