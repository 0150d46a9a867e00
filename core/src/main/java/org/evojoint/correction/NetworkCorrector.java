package org.evojoint.correction;

import java.util.Objects;

import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;

/**
 * Corrects orientations with a net file's network, as the file says to apply it (its target, input mode and limb
 * axis), and compares with the exact correction of the file's joint.
 *
 * <p>Two paths with the same numbers: {@link #correct(double[][], int, double[][])} and
 * {@link #compare(double[][], int, CorrectionComparison[])} run many orientations through the batch kernel
 * ({@link BatchKernel}, tiles of {@value BatchKernel#TILE} patterns, allocating nothing once its buffers have
 * grown), the way to correct a crowd, an animation track or a whole skeleton per frame; {@link #correct(Quaternion)}
 * and {@link #compare(Quaternion)} run one through the query evaluator. The two evaluators are bit-identical by
 * design, and the output is applied by the same code ({@link Metrics#networkCorrected}), so a row corrected in a
 * batch equals the same orientation corrected alone, bit for bit.
 *
 * <p>An {@code endpoint} net's output is a limb direction: its correction is the shortest-arc rotation from the
 * network input's endpoint to it ({@link Metrics#endpointCorrection}), so it needs the limb axis, and the batch path
 * applies it row by row, as it does every target but {@code correction} without a dead zone.
 *
 * <p>The corrected orientation is returned on the net's target hemisphere ({@link NetFile#targetHemisphere()}):
 * for a net trained on the canonical sheet it is negated when its {@code w} is negative (the rotation is the same),
 * so that it is the quaternion the net was trained to point at; otherwise it is as the output gives it.
 *
 * <p>A net with a dead zone ({@link NetFile#deadZone()}) has it applied to the unit output before anything else
 * (both paths, {@link DeadZone#applyToOutput}): the corrections, turns and classifications here are those of the
 * zoned output.
 *
 * <p>Orientations must be unit quaternions (normalise them first: the network's correction is applied to
 * {@code q} as given). Not thread-safe: one corrector per thread; the net file is immutable and may be shared.
 */
public final class NetworkCorrector {

    private final NetFile net;
    private final TargetKind target;
    private final TargetHemisphere sheet;
    private final InputMode mode;
    private final Vec3 axis;
    private final double[] params;
    private final BatchKernel kernel;
    private final QueryEvaluator query;
    private final Joint joint;
    private final double threshold;
    private final double thresholdDeg;
    private final DeadZone zone;
    private final double[] o = new double[4];
    private final double[] s = new double[4];
    /** What the network is fed for {@link #s}: {@code s} itself, or its limb direction (direction mode). */
    private final double[] e = new double[4];
    private final double[] corrected = new double[4];
    private double[][] fed = new double[4][0];
    /** The encoded {@link #fed} in direction mode ({@link InputMode#encode}); {@code fed} itself otherwise. */
    private double[][] enc = fed;
    private double[][] raw = new double[4][0];

    /** A corrector for {@code net}, classifying with the default threshold ({@link Metrics#DEFAULT_THRESHOLD_DEG}). */
    public NetworkCorrector(NetFile net) {
        this(net, Metrics.DEFAULT_THRESHOLD_DEG);
    }

    /** A corrector that counts a correction turning by more than {@code thresholdDeg} degrees as "invalid". */
    public NetworkCorrector(NetFile net, double thresholdDeg) {
        this.net = Objects.requireNonNull(net, "net");
        if (!(thresholdDeg >= 0 && thresholdDeg <= 180)) {
            throw new IllegalArgumentException("the threshold must be in [0, 180] degrees, got " + thresholdDeg);
        }
        this.target = net.target();
        this.sheet = net.targetHemisphere();
        this.mode = net.inputMode();
        this.axis = net.limbAxis();
        this.params = net.network().parameters();
        this.kernel = new BatchKernel(net.network().topology());
        this.query = net.network().newQuery();
        this.joint = net.joint(); // built and validated once, not per orientation
        this.thresholdDeg = thresholdDeg;
        this.threshold = Math.toRadians(thresholdDeg);
        this.zone = net.deadZone();
    }

    public NetFile net() {
        return net;
    }

    /** The joint of the net file, whose exact correction the comparisons use. */
    public Joint joint() {
        return joint;
    }

    /**
     * The network-corrected orientations of the first {@code n} unit orientations {@code q[c][i]} (component-major,
     * {@code c = w, x, y, z}) into {@code corrected[c][i]}, through the batch kernel.
     *
     * @param q         orientations; not modified
     * @param corrected {@code [4][>= n]}; modified (may not alias {@code q})
     */
    public void correct(double[][] q, int n, double[][] corrected) {
        forward(q, n);
        if (target != TargetKind.CORRECTION || zone.active()) {
            for (int i = 0; i < n; i++) {
                apply(q, i);
                for (int c = 0; c < 4; c++) {
                    corrected[c][i] = this.corrected[c];
                }
            }
            return;
        }
        // the common case as one loop over the component arrays: the arithmetic of Metrics.unitOrIdentity and
        // networkCorrected (o q), operation for operation, so the bits are those of the single path
        double[] r0 = raw[0], r1 = raw[1], r2 = raw[2], r3 = raw[3];
        double[] q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
        double[] c0 = corrected[0], c1 = corrected[1], c2 = corrected[2], c3 = corrected[3];
        for (int i = 0; i < n; i++) {
            double ow = r0[i], ox = r1[i], oy = r2[i], oz = r3[i];
            double norm = Math.sqrt(ow * ow + ox * ox + oy * oy + oz * oz);
            if (norm > 0 && norm < Double.POSITIVE_INFINITY) {
                double inv = 1 / norm;
                ow *= inv;
                ox *= inv;
                oy *= inv;
                oz *= inv;
            } else {
                ow = 1;
                ox = 0;
                oy = 0;
                oz = 0;
            }
            double qw = q0[i], qx = q1[i], qy = q2[i], qz = q3[i];
            c0[i] = ow * qw - ox * qx - oy * qy - oz * qz;
            c1[i] = ow * qx + ox * qw + oy * qz - oz * qy;
            c2[i] = ow * qy - ox * qz + oy * qw + oz * qx;
            c3[i] = ow * qz + ox * qy - oy * qx + oz * qw;
        }
        if (sheet != TargetHemisphere.INPUT) {
            double[] c = new double[4];
            for (int i = 0; i < n; i++) {
                for (int k = 0; k < 4; k++) {
                    c[k] = corrected[k][i];
                }
                if (sheet.sign(c, 0) < 0) {
                    for (int k = 0; k < 4; k++) {
                        corrected[k][i] = -c[k];
                    }
                }
            }
        }
    }

    /**
     * The first {@code n} unit orientations {@code q[c][i]} corrected through the batch kernel and compared with
     * their exact correction: {@code out[i]} is what {@link #compare(Quaternion)} gives for row {@code i}.
     */
    public void compare(double[][] q, int n, CorrectionComparison[] out) {
        forward(q, n);
        double[] r = new double[4];
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < 4; c++) {
                r[c] = raw[c][i];
            }
            out[i] = comparison(new Quaternion(q[0][i], q[1][i], q[2][i], q[3][i]),
                    new Quaternion(fed[0][i], fed[1][i], fed[2][i], fed[3][i]), r);
        }
    }

    /** One unit orientation corrected by the network, through the query evaluator. */
    public Quaternion correct(Quaternion q) {
        mode.netInput(q.w(), q.x(), q.y(), q.z(), axis, s, 0);
        mode.encode(s, 0, axis, e, 0);
        query.evaluate(e, 0, o, 0);
        Metrics.unitOutput(o, s[0], s[1], s[2], s[3], axis, target);
        zone.applyToOutput(o, s[0], s[1], s[2], s[3], axis, target);
        Metrics.networkCorrected(o, q.w(), q.x(), q.y(), q.z(), s[0], s[1], s[2], s[3], axis, target, corrected);
        onSheet(corrected);
        return Quaternion.of(corrected, 0);
    }

    /** One unit orientation corrected by the network (through the query evaluator) and exactly. */
    public CorrectionComparison compare(Quaternion q) {
        mode.netInput(q.w(), q.x(), q.y(), q.z(), axis, s, 0);
        mode.encode(s, 0, axis, e, 0);
        double[] r = new double[4];
        query.evaluate(e, 0, r, 0);
        return comparison(q, Quaternion.of(s, 0), r);
    }

    /**
     * The reference inputs of the first {@code n} orientations into {@code fed}, what the network is fed for them
     * into {@code enc}, its raw outputs into {@code raw}.
     */
    private void forward(double[][] q, int n) {
        if (fed[0].length < n) {
            int cap = Math.max(n, 2 * fed[0].length);
            fed = new double[4][cap];
            raw = new double[4][cap];
            enc = mode == InputMode.DIRECTION ? new double[4][cap] : fed;
        }
        mode.netInputs(q, n, axis, fed);
        mode.encodeInto(fed, n, axis, enc);
        kernel.forward(params, enc, n, raw);
    }

    /** Row {@code i} of the last forward pass applied to {@code q}: into {@link #corrected}. */
    private void apply(double[][] q, int i) {
        for (int c = 0; c < 4; c++) {
            o[c] = raw[c][i];
        }
        Metrics.unitOutput(o, fed[0][i], fed[1][i], fed[2][i], fed[3][i], axis, target);
        zone.applyToOutput(o, fed[0][i], fed[1][i], fed[2][i], fed[3][i], axis, target);
        Metrics.networkCorrected(o, q[0][i], q[1][i], q[2][i], q[3][i], fed[0][i], fed[1][i], fed[2][i], fed[3][i],
                axis, target, corrected);
        onSheet(corrected);
    }

    /** {@code c} negated when the net's target hemisphere puts the rotation's other quaternion there. */
    private void onSheet(double[] c) {
        if (sheet.sign(c, 0) < 0) {
            for (int k = 0; k < 4; k++) {
                c[k] = -c[k];
            }
        }
    }

    /** The comparison for the input {@code q}, fed as {@code in}, with raw output {@code r}: one code for both paths. */
    private CorrectionComparison comparison(Quaternion q, Quaternion in, double[] r) {
        double[] u = r.clone();
        Metrics.unitOutput(u, in.w(), in.x(), in.y(), in.z(), axis, target);
        zone.applyToOutput(u, in.w(), in.x(), in.y(), in.z(), axis, target);
        double[] c = new double[4];
        Metrics.networkCorrected(u, q.w(), q.x(), q.y(), q.z(), in.w(), in.x(), in.y(), in.z(), axis, target, c);
        onSheet(c);
        Quaternion netCorrected = Quaternion.of(c, 0);
        double[] k = new double[4];
        if (target == TargetKind.CORRECTION) {
            System.arraycopy(u, 0, k, 0, 4);
        } else if (target == TargetKind.ENDPOINT) {
            Metrics.endpointCorrection(u, in.w(), in.x(), in.y(), in.z(), axis, k);
        } else {
            QuaternionArrays.multiply(u[0], u[1], u[2], u[3], in.w(), -in.x(), -in.y(), -in.z(), k, 0);
        }
        Quaternion netCorrection = Quaternion.of(k, 0);

        Correction e = joint.correct(q);
        double turn = Metrics.turn(u, in.w(), in.x(), in.y(), in.z(), axis, target);
        return new CorrectionComparison(q, target, mode, in, Quaternion.of(r, 0), netCorrection, netCorrected, e,
                Math.toDegrees(Quaternion.geodesicAngle(netCorrected, e.corrected())),
                netCorrected.rotate(axis).distanceTo(e.corrected().rotate(axis)), Math.toDegrees(turn),
                thresholdDeg, turn > threshold);
    }
}
