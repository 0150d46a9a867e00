package org.evojoint.dataset;

import java.util.Arrays;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.QuaternionArrays;

/**
 * An immutable set of patterns: input quaternions, target quaternions and validity flags, stored
 * structure-of-arrays (one array per quaternion component), the layout the training kernels stream over.
 *
 * <p>The component arrays handed out by {@link #inputs()} and {@link #targets()} are views for speed;
 * callers must not modify them.
 */
public final class PatternSet {

    private final int size;
    private final double[][] in;
    private final double[][] out;
    private final boolean[] valid;

    private PatternSet(double[][] in, double[][] out, boolean[] valid) {
        this.size = valid.length;
        this.in = in;
        this.out = out;
        this.valid = valid;
    }

    /** A pattern set from component-major copies of the given arrays ({@code in[c][i]}, {@code c = w,x,y,z}). */
    public static PatternSet of(double[][] in, double[][] out, boolean[] valid) {
        int n = valid.length;
        if (in.length != 4 || out.length != 4) {
            throw new IllegalArgumentException("patterns have 4 input and 4 output components");
        }
        double[][] ic = new double[4][], oc = new double[4][];
        for (int c = 0; c < 4; c++) {
            if (in[c].length != n || out[c].length != n) {
                throw new IllegalArgumentException("component arrays must all have " + n + " entries");
            }
            ic[c] = in[c].clone();
            oc[c] = out[c].clone();
        }
        return new PatternSet(ic, oc, valid.clone());
    }

    public static PatternSet empty() {
        return new PatternSet(new double[4][0], new double[4][0], new boolean[0]);
    }

    public int size() {
        return size;
    }

    public boolean isEmpty() {
        return size == 0;
    }

    public Quaternion input(int i) {
        return new Quaternion(in[0][i], in[1][i], in[2][i], in[3][i]);
    }

    public Quaternion target(int i) {
        return new Quaternion(out[0][i], out[1][i], out[2][i], out[3][i]);
    }

    public boolean valid(int i) {
        return valid[i];
    }

    /** Input component arrays {@code [w, x, y, z][pattern]}; a view, not to be modified. */
    public double[][] inputs() {
        return in;
    }

    /** Target component arrays {@code [w, x, y, z][pattern]}; a view, not to be modified. */
    public double[][] targets() {
        return out;
    }

    public int invalidCount() {
        int k = 0;
        for (boolean v : valid) {
            if (!v) {
                k++;
            }
        }
        return k;
    }

    /** The share of invalid patterns, or NaN for an empty set. */
    public double invalidShare() {
        return size == 0 ? Double.NaN : invalidCount() / (double) size;
    }

    /**
     * The target representation these patterns are consistent with: with {@code correction} the valid patterns
     * have exactly the identity (or, on the canonical target hemisphere, its negation) as target, with
     * {@code corrected} exactly their input (or its negation), with {@code endpoint} every pattern has a pure
     * quaternion target ({@code w} exactly 0) whose {@code (x, y, z)} is unit (within
     * {@link Joint#UNIT_TOLERANCE}, the inputs' tolerance). A valid pattern's target has {@code w = +-1},
     * {@code +-q.w} or 0 for the three kinds, so one valid input with {@code w != 0} tells them apart. Null when
     * the patterns fit none of the kinds, or more than one (for example when there are no valid patterns).
     */
    public TargetKind inferTarget() {
        boolean identity = true, input = true, endpoint = true;
        for (int i = 0; i < size && (identity || input || endpoint); i++) {
            double w = out[0][i], x = out[1][i], y = out[2][i], z = out[3][i];
            endpoint &= w == 0 && Math.abs(Math.sqrt(x * x + y * y + z * z) - 1) <= Joint.UNIT_TOLERANCE;
            if (!valid[i]) {
                continue;
            }
            identity &= (w == 1 || w == -1) && x == 0 && y == 0 && z == 0;
            boolean same = true, opposite = true;
            for (int c = 0; c < 4; c++) {
                same &= out[c][i] == in[c][i];
                opposite &= out[c][i] == -in[c][i];
            }
            input &= same || opposite;
        }
        int fits = (identity ? 1 : 0) + (input ? 1 : 0) + (endpoint ? 1 : 0);
        if (fits != 1) {
            return null;
        }
        return identity ? TargetKind.CORRECTION : input ? TargetKind.CORRECTED : TargetKind.ENDPOINT;
    }

    /**
     * The target hemisphere these patterns are consistent with, for targets of kind {@code kind}: with every
     * corrected orientation ({@code t q} for {@code correction}, {@code t} for {@code corrected}) on its input's
     * side ({@code <t q, q> = t.w >= 0}, respectively {@code <t, q> >= 0}) they fit {@link TargetHemisphere#INPUT};
     * with every corrected orientation canonical they fit {@link TargetHemisphere#CANONICAL}. Null when they fit
     * neither, or both (as every set whose inputs and corrected orientations all have {@code w > 0} does), and
     * always for {@code endpoint}, whose directions have no hemisphere.
     */
    public TargetHemisphere inferTargetHemisphere(TargetKind kind) {
        if (kind == TargetKind.ENDPOINT) {
            return null;
        }
        boolean inputSide = true, canonical = true;
        double[] t = new double[4], q = new double[4], c = new double[4];
        for (int i = 0; i < size && (inputSide || canonical); i++) {
            for (int k = 0; k < 4; k++) {
                t[k] = out[k][i];
                q[k] = in[k][i];
            }
            if (kind == TargetKind.CORRECTION) {
                inputSide &= t[0] >= 0;
                if (valid[i]) {
                    for (int k = 0; k < 4; k++) {
                        c[k] = t[0] * q[k];
                    }
                } else {
                    QuaternionArrays.multiply(t, 0, q, 0, c, 0);
                }
            } else {
                inputSide &= t[0] * q[0] + t[1] * q[1] + t[2] * q[2] + t[3] * q[3] >= 0;
                System.arraycopy(t, 0, c, 0, 4);
            }
            canonical &= TargetHemisphere.CANONICAL.sign(c, 0) > 0;
        }
        return inputSide == canonical ? null : inputSide ? TargetHemisphere.INPUT : TargetHemisphere.CANONICAL;
    }

    /** The concatenation of several sets, in order. */
    public static PatternSet concat(PatternSet... sets) {
        int n = 0;
        for (PatternSet s : sets) {
            n += s.size;
        }
        double[][] ic = new double[4][n], oc = new double[4][n];
        boolean[] v = new boolean[n];
        int at = 0;
        for (PatternSet s : sets) {
            for (int c = 0; c < 4; c++) {
                System.arraycopy(s.in[c], 0, ic[c], at, s.size);
                System.arraycopy(s.out[c], 0, oc[c], at, s.size);
            }
            System.arraycopy(s.valid, 0, v, at, s.size);
            at += s.size;
        }
        return new PatternSet(ic, oc, v);
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof PatternSet)) {
            return false;
        }
        PatternSet p = (PatternSet) o;
        return Arrays.deepEquals(in, p.in) && Arrays.deepEquals(out, p.out) && Arrays.equals(valid, p.valid);
    }

    @Override
    public int hashCode() {
        return Arrays.deepHashCode(in) * 31 + Arrays.hashCode(valid);
    }

    /** Accumulates patterns one at a time. */
    public static final class Builder {
        private double[][] in = new double[4][16], out = new double[4][16];
        private boolean[] valid = new boolean[16];
        private int n;

        public Builder(int expected) {
            int cap = Math.max(1, expected);
            in = new double[4][cap];
            out = new double[4][cap];
            valid = new boolean[cap];
        }

        public Builder add(double[] input, double[] target, boolean isValid) {
            if (n == valid.length) {
                int cap = n * 2;
                for (int c = 0; c < 4; c++) {
                    in[c] = Arrays.copyOf(in[c], cap);
                    out[c] = Arrays.copyOf(out[c], cap);
                }
                valid = Arrays.copyOf(valid, cap);
            }
            for (int c = 0; c < 4; c++) {
                in[c][n] = input[c];
                out[c][n] = target[c];
            }
            valid[n++] = isValid;
            return this;
        }

        public int size() {
            return n;
        }

        public PatternSet build() {
            double[][] ic = new double[4][], oc = new double[4][];
            for (int c = 0; c < 4; c++) {
                ic[c] = Arrays.copyOf(in[c], n);
                oc[c] = Arrays.copyOf(out[c], n);
            }
            return new PatternSet(ic, oc, Arrays.copyOf(valid, n));
        }
    }
}
