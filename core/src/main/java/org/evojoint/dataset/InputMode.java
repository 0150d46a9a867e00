package org.evojoint.dataset;

import java.util.List;

import org.evojoint.io.Labeled;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;

/**
 * What a network is fed for an orientation {@code q} (the net file's {@code io.inputMode}, the configuration's
 * {@code dataset.inputMode}).
 *
 * <p>A joint constraint depends only on where the limb's endpoint {@code u = q a q*} lies, and {@code q}'s swing
 * {@code s} (the swing-twist decomposition {@code q = s t} about the limb axis {@code a}, {@code t} a twist about
 * {@code a}, {@code s} taken with {@code w >= 0}) puts the endpoint in the same place. So the correction of
 * {@code q} is the correction of {@code s}: a network that learnt corrections of swings corrects any orientation
 * when it is shown the swing. {@link #SWING} does that; {@link #DIRECTION} shows it the limb direction
 * {@code u = s a s*} the swing puts the limb in, as the pure quaternion {@code (0, u)}; {@link #QUATERNION} shows
 * it {@code q} itself, the paper's raw input, which is only meaningful for orientations like those it was trained
 * on.
 *
 * <p>Each mode has a <em>reference</em> input, {@link #netInput}: {@code q} itself, or its swing {@code s} in swing
 * and direction mode. The outputs are applied to the reference ({@code k = o s*} for target {@code corrected},
 * {@code u} the reference's endpoint for target {@code endpoint}), and {@link #trainingSet} gives the patterns of
 * reference inputs with their targets; what the network is fed is {@link #encode} of the reference: the reference
 * itself, or in direction mode {@code (0, s a s*)}. The swing and its direction determine each other (but at
 * {@code u = -a}, where neither is unique), so direction mode changes what the network sees, not what it is asked:
 * the map {@code u -> b} of target {@code endpoint} is the identity inside the region, which a network with
 * links from its inputs to its outputs holds exactly, where from {@code s} it is a quadratic function.
 *
 * <p>How the output is applied in swing mode (docs/net-format.md): with target {@code correction} the unit
 * output {@code o} is the correction {@code k} and the corrected orientation is {@code k q}; with target
 * {@code corrected} the output approximates {@code k s}, so {@code k = o s*} and the corrected orientation is
 * {@code k q} (which is {@code o} itself, up to sign, when {@code q} is its own swing); with target
 * {@code endpoint} the output's direction {@code b^} gives {@code k = between(u, b^)}, {@code u} the endpoint of
 * the network input (which is {@code q}'s), and the corrected orientation is {@code k q}.
 */
public enum InputMode implements Labeled {
    /** The swing of {@code q} about the limb axis, on the hemisphere {@code w >= 0}; the default for new nets. */
    SWING("swing"),
    /** {@code q} unchanged: the paper's input; what a net file without {@code io.inputMode} means. */
    QUATERNION("quaternion"),
    /**
     * The limb direction {@code u = s a s*} (the endpoint of {@code q}, computed from its swing {@code s}) as the
     * pure quaternion {@code (0, u)}; the reference input is the swing, as in {@link #SWING}.
     */
    DIRECTION("direction");

    /**
     * A component along the limb axis at most this large is rounding, not twist (a twist of at most 2e-12
     * radians): the swings the {@code swing} sampler draws for any limb axis have such components, and taking
     * them as their own swings makes both input modes feed a net the same bits on them.
     */
    public static final double NO_TWIST = 1e-12;

    private final String label;

    InputMode(String label) {
        this.label = label;
    }

    @Override
    public String label() {
        return label;
    }

    /** The mode of this label, or null. */
    public static InputMode fromLabel(String label) {
        return Labeled.fromLabel(InputMode.class, label);
    }

    /** Every label, in declaration order. */
    public static List<String> labels() {
        return Labeled.labels(values());
    }

    /**
     * Writes the reference input for {@code q = (w, x, y, z)} to {@code out[off..off+3]}: {@code q} itself, or its
     * swing about the unit axis {@code a} ({@link #swing}) in swing and direction mode. What the network is fed is
     * its {@link #encode}.
     */
    public void netInput(double w, double x, double y, double z, Vec3 a, double[] out, int off) {
        if (this != QUATERNION) {
            swing(w, x, y, z, a.x(), a.y(), a.z(), out, off);
        } else {
            out[off] = w;
            out[off + 1] = x;
            out[off + 2] = y;
            out[off + 3] = z;
        }
    }

    /** The reference inputs ({@link #netInput}) of the first {@code n} orientations {@code q[c][i]} into {@code out[c][i]}. */
    public void netInputs(double[][] q, int n, Vec3 a, double[][] out) {
        double[] q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
        double[] o0 = out[0], o1 = out[1], o2 = out[2], o3 = out[3];
        if (this == QUATERNION) {
            System.arraycopy(q0, 0, o0, 0, n);
            System.arraycopy(q1, 0, o1, 0, n);
            System.arraycopy(q2, 0, o2, 0, n);
            System.arraycopy(q3, 0, o3, 0, n);
            return;
        }
        double ax = a.x(), ay = a.y(), az = a.z();
        double[] s = new double[4];
        for (int i = 0; i < n; i++) {
            swing(q0[i], q1[i], q2[i], q3[i], ax, ay, az, s, 0);
            o0[i] = s[0];
            o1[i] = s[1];
            o2[i] = s[2];
            o3[i] = s[3];
        }
    }

    /**
     * What the network is fed for the reference input {@code r[off..off+3]} ({@link #netInput}), into
     * {@code out[outOff..outOff+3]}: the reference itself, or in direction mode {@code (0, r a r*)}, rotated as
     * {@link QuaternionArrays#rotate} rotates (docs/net-format.md). {@code out} may be {@code r} at the same offset.
     */
    public void encode(double[] r, int off, Vec3 a, double[] out, int outOff) {
        if (this != DIRECTION) {
            if (out != r || outOff != off) {
                System.arraycopy(r, off, out, outOff, 4);
            }
            return;
        }
        QuaternionArrays.rotate(r[off], r[off + 1], r[off + 2], r[off + 3], a.x(), a.y(), a.z(), out, outOff + 1);
        out[outOff] = 0;
    }

    /**
     * What the network is fed for the first {@code n} reference inputs {@code r[c][i]}: {@code r} itself (not a
     * copy) but in direction mode, where a new {@code [4][n]} array of {@code (0, r a r*)}.
     */
    public double[][] encode(double[][] r, int n, Vec3 a) {
        if (this != DIRECTION) {
            return r;
        }
        double[][] out = new double[4][n];
        encodeInto(r, n, a, out);
        return out;
    }

    /** {@link #encode(double[][], int, Vec3)} into {@code out} ({@code [4][>= n]}), which may be {@code r}. */
    public void encodeInto(double[][] r, int n, Vec3 a, double[][] out) {
        if (this != DIRECTION) {
            if (out != r) {
                for (int c = 0; c < 4; c++) {
                    System.arraycopy(r[c], 0, out[c], 0, n);
                }
            }
            return;
        }
        double ax = a.x(), ay = a.y(), az = a.z();
        double[] u = new double[3];
        for (int i = 0; i < n; i++) {
            QuaternionArrays.rotate(r[0][i], r[1][i], r[2][i], r[3][i], ax, ay, az, u, 0);
            out[0][i] = 0;
            out[1][i] = u[0];
            out[2][i] = u[1];
            out[3][i] = u[2];
        }
    }

    /**
     * What the network is fed for the patterns of {@code set} (orientations {@code q} with their targets): the
     * {@link #encode} of the reference inputs of {@link #trainingSet}; what evaluating or applying a net starts from.
     */
    public double[][] fedInputs(PatternSet set, TargetKind target, TargetHemisphere hemisphere, Vec3 a) {
        return encode(trainingSet(set, target, hemisphere, a).inputs(), set.size(), a);
    }

    /**
     * The patterns a network of this mode is trained on: {@code ref}'s ({@link #trainingSet}) with their inputs
     * {@linkplain #encode encoded}, targets and validity kept; {@code ref} itself but in direction mode.
     */
    public PatternSet fed(PatternSet ref, Vec3 a) {
        if (this != DIRECTION) {
            return ref;
        }
        boolean[] valid = new boolean[ref.size()];
        for (int i = 0; i < valid.length; i++) {
            valid[i] = ref.valid(i);
        }
        return PatternSet.of(encode(ref.inputs(), ref.size(), a), ref.targets(), valid);
    }

    /**
     * The swing of the unit {@code q} about the unit axis {@code a}, with {@code w >= 0}, exactly as
     * docs/net-format.md writes it (a re-implementation reproduces it bit for bit):
     * {@code p = x ax + y ay + z az}; when {@code |p| <= }{@value #NO_TWIST}, {@code q} is its own swing
     * ({@code -q} when {@code w < 0}); otherwise the twist is {@code t = (w, p a) / |(w, p a)|} and the swing {@code s = q t*}
     * (negated when {@code s.w < 0}). When {@code |(w, p a)|} is 0 (a turn by pi that leaves no twist to
     * measure) the swing is {@code q}, as for {@code p == 0}.
     */
    public static void swing(double w, double x, double y, double z, double ax, double ay, double az,
                             double[] out, int off) {
        double p = x * ax + y * ay + z * az;
        double tw = w, tx = p * ax, ty = p * ay, tz = p * az;
        double n = Math.sqrt(tw * tw + tx * tx + ty * ty + tz * tz);
        if (Math.abs(p) <= NO_TWIST || n == 0) {
            double sign = w < 0 ? -1 : 1;
            out[off] = sign * w;
            out[off + 1] = sign * x;
            out[off + 2] = sign * y;
            out[off + 3] = sign * z;
            return;
        }
        double inv = 1 / n; // one division, not four: the batch path's throughput is bound by divisions
        QuaternionArrays.multiply(w, x, y, z, tw * inv, -tx * inv, -ty * inv, -tz * inv, out, off);
        if (out[off] < 0) {
            for (int c = 0; c < 4; c++) {
                out[off + c] = -out[off + c];
            }
        }
    }

    /**
     * The patterns of this mode's reference inputs with their targets, from patterns of orientations {@code q}
     * (what a network is trained on is their {@link #fed}):
     * for {@link #QUATERNION} the set itself; for {@link #SWING} and {@link #DIRECTION}, {@code (s, the target of s)} for each
     * {@code q}'s swing {@code s}. The correction of {@code s} is that of {@code q} (the same endpoint), so a
     * {@code correction} target stays; a {@code corrected} target {@code T = k q} becomes {@code k s = T q* s},
     * on {@code s}'s side of the hypersphere. Validity stays. When every {@code q} is its own swing (the
     * {@code swing} sampler's patterns, whatever the limb axis) the result is the input itself.
     */
    public PatternSet trainingSet(PatternSet set, TargetKind target, Vec3 a) {
        return trainingSet(set, target, TargetHemisphere.INPUT, a);
    }

    /**
     * {@link #trainingSet(PatternSet, TargetKind, Vec3)} for targets on {@code hemisphere}. On
     * {@link TargetHemisphere#INPUT} a swing's target is as said there. On {@link TargetHemisphere#CANONICAL} the
     * swing {@code s} gets the target of the canonical sheet for {@code s} itself, so that it is a function of what
     * the network is fed: with {@code k' = +-k} the pattern's correction ({@code T}, or {@code T q*} for
     * {@code corrected}) and {@code c = +-k' s} with {@code w >= 0}, target {@code corrected} becomes {@code c} and
     * {@code correction} becomes {@code c s* = +-k'}. A pattern whose input is its own swing keeps its target.
     */
    public PatternSet trainingSet(PatternSet set, TargetKind target, TargetHemisphere hemisphere, Vec3 a) {
        if (this == QUATERNION) {
            return set;
        }
        int n = set.size();
        double[][] q = set.inputs(), tg = set.targets();
        double[][] in = new double[4][n], out = new double[4][n];
        boolean[] valid = new boolean[n];
        double[] s = new double[4], k = new double[4], ks = new double[4];
        boolean canonical = hemisphere == TargetHemisphere.CANONICAL, correction = target == TargetKind.CORRECTION;
        boolean changed = false;
        for (int i = 0; i < n; i++) {
            swing(q[0][i], q[1][i], q[2][i], q[3][i], a.x(), a.y(), a.z(), s, 0);
            boolean same = s[0] == q[0][i] && s[1] == q[1][i] && s[2] == q[2][i] && s[3] == q[3][i];
            changed |= !same;
            valid[i] = set.valid(i);
            for (int c = 0; c < 4; c++) {
                in[c][i] = s[c];
                out[c][i] = tg[c][i];
            }
            // a pattern that is its own swing keeps its target, and so do a correction on the input's sheet and an
            // endpoint (s a s* = q a q*: the same limb direction, so the same nearest valid one)
            if (same || correction && !canonical || target == TargetKind.ENDPOINT) {
                continue;
            }
            if (correction) {
                for (int c = 0; c < 4; c++) {
                    k[c] = tg[c][i];
                }
            } else { // k = T q*
                QuaternionArrays.multiply(tg[0][i], tg[1][i], tg[2][i], tg[3][i], q[0][i], -q[1][i], -q[2][i],
                        -q[3][i], k, 0);
            }
            QuaternionArrays.multiply(k[0], k[1], k[2], k[3], s[0], s[1], s[2], s[3], ks, 0);
            double sign = canonical ? TargetHemisphere.CANONICAL.sign(ks, 0)
                    : ks[0] * s[0] + ks[1] * s[1] + ks[2] * s[2] + ks[3] * s[3] < 0 ? -1 : 1;
            for (int c = 0; c < 4; c++) {
                out[c][i] = sign * (correction ? k[c] : ks[c]);
            }
        }
        return changed ? PatternSet.of(in, out, valid) : set;
    }
}
