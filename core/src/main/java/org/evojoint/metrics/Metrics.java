package org.evojoint.metrics;

import java.util.EnumMap;
import java.util.Map;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Network;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;

/**
 * Error measures of network outputs against a pattern set.
 *
 * <ul>
 *   <li>SSE and MSE compare the raw outputs with the targets.</li>
 *   <li>For the geometric measures the output {@code o} is normalised to a unit quaternion before it is
 *       applied; a zero (or non-finite) output counts as the identity. With target {@code correction} the
 *       network-corrected orientation is {@code o q}, with {@code corrected} it is {@code o}; the ideal one is
 *       {@code k q}, respectively the target.</li>
 *   <li>Pythagorean error (the paper's l2 norm as its section 3.1 defines it): the distance between the limb
 *       endpoints under the ideal and the network-corrected orientation, for a limb of length 1. Its raw
 *       variant applies the output as it is, unnormalised: the sandwich product {@code p v p*} of the
 *       network-corrected quaternion {@code p} (of length {@code |o|}) turns the limb and scales it by
 *       {@code |p|^2}, so an output of the wrong length shows as an error.</li>
 *   <li>4-D distance (the "four-dimensional Pythagorean error between the ideal quaternion correction and the
 *       corresponding neural network output" of the paper's Fig. 5): {@code min(|o - t|, |o + t|)}, the
 *       Euclidean distance in R^4 between the output {@code o} and the target {@code t} it was trained on
 *       (the one SSE compares with), taken to the nearer of {@code t} and {@code -t}, which are the same
 *       rotation. Raw: {@code o} as it is; normalised: {@code o} made unit as above. For target
 *       {@code correction} that compares the network's correction with the exact one, for {@code corrected} the
 *       network-corrected orientation with the ideal one; both are the same distance, right-multiplying by a
 *       unit {@code q} keeping distances, and so is the one of target {@code endpoint} below.</li>
 *   <li>Angular error: the geodesic angle between those two orientations, in degrees.</li>
 *   <li>Validity: the network classifies a pattern invalid when its correction turns by more than the
 *       threshold: the rotation angle of {@code o} (target {@code correction}), or the angle between {@code o}
 *       and the input (target {@code corrected}).</li>
 *   <li>Target {@code endpoint}: the output's {@code (x, y, z)} is the network's limb direction {@code b^}
 *       (normalised; a zero or non-finite one counts as the limb's own direction {@code u}, that is the
 *       identity), its {@code w} is ignored; the correction is {@code between(u, b^)} with {@code u = p a p*}
 *       for the network input {@code p} ({@link #unitOutput}, {@link #endpointCorrection}), and the ideal
 *       corrected orientation is {@code between(u, b) q}. The raw Pythagorean error compares the raw output
 *       with the target {@code (0, b)} it was trained on: {@code |(o.x, o.y, o.z) - b|}. The 4-D distance
 *       compares corrections, as for the other targets: {@code between(u, b^)} with the exact
 *       {@code between(u, b)} (normalised), or the former scaled by {@code |(o.x, o.y, o.z)|} (raw, so that a
 *       direction of the wrong length shows; {@code w} shows only in SSE). The turn is the angle between
 *       {@code u} and {@code b^}.</li>
 *   <li>Input mode ({@link InputMode}): in swing mode the network is fed the swing {@code s} of each input
 *       {@code q}; its correction {@code k} ({@code o}, or {@code o s*} for target {@code corrected}) is applied
 *       to {@code q} itself and compared with {@code q}'s own target. SSE then compares the outputs with the
 *       targets the network was trained on, those of the swings ({@link InputMode#trainingSet}).</li>
 * </ul>
 */
public final class Metrics {

    /** The default validity threshold in degrees. */
    public static final double DEFAULT_THRESHOLD_DEG = 1.0;

    private Metrics() {
    }

    /** {@code sum_i sum_c (outputs[c][i] - targets[c][i])^2} over the first {@code n} patterns. */
    public static double sse(double[][] outputs, double[][] targets, int n) {
        double s = 0;
        for (int c = 0; c < 4; c++) {
            double[] o = outputs[c], t = targets[c];
            for (int i = 0; i < n; i++) {
                double d = o[i] - t[i];
                s += d * d;
            }
        }
        return s;
    }

    /**
     * All measures of the outputs {@code outputs[c][i]} (component-major, as the batch evaluator produces
     * them) on {@code data}, for a network fed the inputs themselves ({@link InputMode#QUATERNION}).
     */
    public static ErrorReport evaluate(PatternSet data, double[][] outputs, TargetKind target, Vec3 limbAxis,
                                       double thresholdDeg) {
        return evaluate(data, outputs, target, InputMode.QUATERNION, limbAxis, thresholdDeg);
    }

    /** All measures of {@code net} on {@code data}, fed as {@code mode} says, targets on the input's hemisphere. */
    public static ErrorReport evaluate(Network net, PatternSet data, TargetKind target, InputMode mode,
                                       Vec3 limbAxis, double thresholdDeg) {
        return evaluate(net, data, target, TargetHemisphere.INPUT, mode, limbAxis, thresholdDeg);
    }

    /** All measures of {@code net} on {@code data} with targets on {@code hemisphere}, fed as {@code mode} says. */
    public static ErrorReport evaluate(Network net, PatternSet data, TargetKind target, TargetHemisphere hemisphere,
                                       InputMode mode, Vec3 limbAxis, double thresholdDeg) {
        double[][] in = mode.fedInputs(data, target, hemisphere, limbAxis);
        return evaluate(data, net.forward(in, data.size()), target, hemisphere, mode, limbAxis, thresholdDeg);
    }

    /**
     * {@link #evaluateSplits(Network, Dataset, TargetKind, TargetHemisphere, InputMode, Vec3, double)} with targets
     * on the input's hemisphere.
     */
    public static Map<Split, ErrorReport> evaluateSplits(Network net, Dataset data, TargetKind target,
                                                         InputMode mode, Vec3 limbAxis, double thresholdDeg) {
        return evaluateSplits(net, data, target, TargetHemisphere.INPUT, mode, limbAxis, thresholdDeg);
    }

    /**
     * All measures of {@code net} on every non-empty split of {@code data}, fed as {@code mode} says, in split
     * order; an empty split has no entry. What runs report and record in their net files.
     */
    public static Map<Split, ErrorReport> evaluateSplits(Network net, Dataset data, TargetKind target,
                                                         TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                                         double thresholdDeg) {
        return evaluateSplits(net, data, target, hemisphere, mode, limbAxis, thresholdDeg, DeadZone.NONE);
    }

    /** {@link #evaluateSplits(Network, Dataset, TargetKind, TargetHemisphere, InputMode, Vec3, double)} with {@code zone}. */
    public static Map<Split, ErrorReport> evaluateSplits(Network net, Dataset data, TargetKind target,
                                                         TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                                         double thresholdDeg, DeadZone zone) {
        Map<Split, ErrorReport> metrics = new EnumMap<>(Split.class);
        for (Split s : Split.values()) {
            PatternSet set = data.split(s);
            if (!set.isEmpty()) {
                double[][] in = mode.fedInputs(set, target, hemisphere, limbAxis);
                metrics.put(s, evaluate(set, net.forward(in, set.size()), target, hemisphere, mode, limbAxis,
                        thresholdDeg, zone));
            }
        }
        return metrics;
    }

    /**
     * {@link #evaluate(PatternSet, double[][], TargetKind, TargetHemisphere, InputMode, Vec3, double)} with targets
     * on the input's hemisphere.
     */
    public static ErrorReport evaluate(PatternSet data, double[][] outputs, TargetKind target, InputMode mode,
                                       Vec3 limbAxis, double thresholdDeg) {
        return evaluate(data, outputs, target, TargetHemisphere.INPUT, mode, limbAxis, thresholdDeg);
    }

    /**
     * All measures of the outputs {@code outputs[c][i]} of a network fed as {@code mode} says (the outputs for
     * the inputs {@code mode.fedInputs(data, target, hemisphere, limbAxis)}) on {@code data}, whose
     * targets are on {@code hemisphere}. Only SSE and MSE depend on the hemisphere (in swing mode, through the
     * swings' targets): the other measures compare rotations, or take the nearer of {@code t} and {@code -t}.
     */
    public static ErrorReport evaluate(PatternSet data, double[][] outputs, TargetKind target,
                                       TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                       double thresholdDeg) {
        return evaluate(data, outputs, target, hemisphere, mode, limbAxis, thresholdDeg, DeadZone.NONE);
    }

    /**
     * {@link #evaluate(PatternSet, double[][], TargetKind, TargetHemisphere, InputMode, Vec3, double)} with the
     * dead zone {@code zone} applied to every unit output before it is used ({@link DeadZone#applyToOutput}); the
     * raw measures use that output scaled to the raw output's length. SSE and MSE compare the raw outputs, which
     * the zone does not change: they are what training minimised.
     */
    public static ErrorReport evaluate(PatternSet data, double[][] outputs, TargetKind target,
                                       TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                       double thresholdDeg, DeadZone zone) {
        int n = data.size();
        PatternSet fed = mode.trainingSet(data, target, hemisphere, limbAxis);
        double[][] in = data.inputs(), tg = data.targets(), s = fed.inputs();
        double threshold = Math.toRadians(thresholdDeg);
        double[][] ft = fed.targets();
        double sumPy = 0, maxPy = 0, sumAng = 0, maxAng = 0;
        double sumPyRaw = 0, maxPyRaw = 0, sumD4 = 0, maxD4 = 0, sumD4Raw = 0, maxD4Raw = 0;
        long tp = 0, fp = 0, tn = 0, fn = 0;
        double[] net = new double[4], ideal = new double[4], o = new double[4], raw = new double[4];
        double[] rawNet = new double[4], kNet = new double[4];
        double[] eNet = new double[3], eIdeal = new double[3], eRaw = new double[3];
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < 4; c++) {
                o[c] = outputs[c][i];
                raw[c] = o[c];
            }
            double qw = in[0][i], qx = in[1][i], qy = in[2][i], qz = in[3][i];
            double sw = s[0][i], sx = s[1][i], sy = s[2][i], sz = s[3][i];
            unitOutput(o, sw, sx, sy, sz, limbAxis, target);
            if (!Double.isFinite(raw[0] + raw[1] + raw[2] + raw[3])) {
                System.arraycopy(o, 0, raw, 0, 4); // no length to show: counts as the identity, as below
            }
            if (zone.active()) {
                zoned(zone, o, raw, sw, sx, sy, sz, limbAxis, target);
            }
            boolean endpoint = target == TargetKind.ENDPOINT;
            double d4, d4Raw;
            if (!endpoint) {
                networkCorrected(o, qw, qx, qy, qz, sw, sx, sy, sz, limbAxis, target, net);
            }
            if (target == TargetKind.CORRECTION) {
                d4Raw = distance4d(raw, ft[0][i], ft[1][i], ft[2][i], ft[3][i]);
                d4 = distance4d(o, ft[0][i], ft[1][i], ft[2][i], ft[3][i]);
                QuaternionArrays.multiply(tg[0][i], tg[1][i], tg[2][i], tg[3][i], qw, qx, qy, qz, ideal, 0);
            } else if (endpoint) { // between(u, b) q, the arithmetic of the exact correction
                QuaternionArrays.rotate(qw, qx, qy, qz, limbAxis.x(), limbAxis.y(), limbAxis.z(), eIdeal, 0);
                QuaternionArrays.between(eIdeal[0], eIdeal[1], eIdeal[2], tg[1][i], tg[2][i], tg[3][i], ideal, 0);
                // the 4-D distances compare corrections, as for the other targets: the network's between(u, b^)
                // (raw: at the length of the output's direction) with the exact between(u, b)
                endpointCorrection(o, sw, sx, sy, sz, limbAxis, kNet);
                // the network-corrected orientation k q, as networkCorrected forms it, from the one correction
                QuaternionArrays.multiply(kNet[0], kNet[1], kNet[2], kNet[3], qw, qx, qy, qz, net, 0);
                d4 = distance4d(kNet, ideal[0], ideal[1], ideal[2], ideal[3]);
                double len = Math.sqrt(raw[1] * raw[1] + raw[2] * raw[2] + raw[3] * raw[3]);
                for (int c = 0; c < 4; c++) {
                    kNet[c] *= len;
                }
                d4Raw = distance4d(kNet, ideal[0], ideal[1], ideal[2], ideal[3]);
                QuaternionArrays.multiply(ideal[0], ideal[1], ideal[2], ideal[3], qw, qx, qy, qz, ideal, 0);
            } else {
                d4Raw = distance4d(raw, ft[0][i], ft[1][i], ft[2][i], ft[3][i]);
                d4 = distance4d(o, ft[0][i], ft[1][i], ft[2][i], ft[3][i]);
                for (int c = 0; c < 4; c++) {
                    ideal[c] = tg[c][i];
                }
            }
            double turn = turn(o, sw, sx, sy, sz, limbAxis, target);
            QuaternionArrays.rotate(net[0], net[1], net[2], net[3], limbAxis.x(), limbAxis.y(), limbAxis.z(), eNet, 0);
            QuaternionArrays.rotate(ideal[0], ideal[1], ideal[2], ideal[3], limbAxis.x(), limbAxis.y(), limbAxis.z(),
                    eIdeal, 0);
            double dx = eNet[0] - eIdeal[0], dy = eNet[1] - eIdeal[1], dz = eNet[2] - eIdeal[2];
            double py = Math.sqrt(dx * dx + dy * dy + dz * dz);
            if (endpoint) { // the raw output's own direction, at its length
                eRaw[0] = raw[1];
                eRaw[1] = raw[2];
                eRaw[2] = raw[3];
            } else {
                networkCorrected(raw, qw, qx, qy, qz, sw, sx, sy, sz, limbAxis, target, rawNet);
                sandwich(rawNet, limbAxis, eRaw);
            }
            double rx = eRaw[0] - eIdeal[0], ry = eRaw[1] - eIdeal[1], rz = eRaw[2] - eIdeal[2];
            double pyRaw = Math.sqrt(rx * rx + ry * ry + rz * rz);
            sumPyRaw += pyRaw;
            maxPyRaw = Math.max(maxPyRaw, pyRaw);
            sumD4 += d4;
            maxD4 = Math.max(maxD4, d4);
            sumD4Raw += d4Raw;
            maxD4Raw = Math.max(maxD4Raw, d4Raw);
            double ang = Math.toDegrees(QuaternionArrays.geodesicAngle(net[0], net[1], net[2], net[3],
                    ideal[0], ideal[1], ideal[2], ideal[3]));
            sumPy += py;
            maxPy = Math.max(maxPy, py);
            sumAng += ang;
            maxAng = Math.max(maxAng, ang);
            boolean predictedInvalid = turn > threshold;
            if (data.valid(i)) {
                if (predictedInvalid) {
                    fp++;
                } else {
                    tn++;
                }
            } else if (predictedInvalid) {
                tp++;
            } else {
                fn++;
            }
        }
        double sse = sse(outputs, fed.targets(), n);
        return new ErrorReport(n, sse, n == 0 ? Double.NaN : sse / (4.0 * n), mean(sumPy, n), maxPy,
                mean(sumAng, n), maxAng, mean(sumPyRaw, n), maxPyRaw, mean(sumD4, n), maxD4, mean(sumD4Raw, n),
                maxD4Raw, thresholdDeg, new Confusion(tp, fp, tn, fn));
    }

    /**
     * The unit output {@code o} through the dead zone, and the raw output {@code raw} replaced by the result at
     * the raw output's length (a zero raw output stays zero); for target {@code endpoint} the raw output's
     * {@code (x, y, z)} by the zoned direction at its length, its ignored {@code w} kept.
     */
    private static void zoned(DeadZone zone, double[] o, double[] raw, double sw, double sx, double sy, double sz,
                              Vec3 limbAxis, TargetKind target) {
        double before0 = o[0], before1 = o[1], before2 = o[2], before3 = o[3];
        zone.applyToOutput(o, sw, sx, sy, sz, limbAxis, target);
        if (o[0] == before0 && o[1] == before1 && o[2] == before2 && o[3] == before3) {
            return; // unchanged: the raw output too, bit for bit
        }
        if (target == TargetKind.ENDPOINT) {
            double len = Math.sqrt(raw[1] * raw[1] + raw[2] * raw[2] + raw[3] * raw[3]);
            for (int c = 1; c < 4; c++) {
                raw[c] = o[c] * len;
            }
            return;
        }
        double len = Math.sqrt(raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2] + raw[3] * raw[3]);
        for (int c = 0; c < 4; c++) {
            raw[c] = o[c] * len;
        }
    }

    /**
     * The turn in radians of the network's correction for every pattern of {@code data} ({@link #turn}), from
     * the outputs {@code outputs[c][i]} of a network fed as {@code mode} says, after the dead zone {@code zone}.
     */
    public static double[] turns(PatternSet data, double[][] outputs, TargetKind target, InputMode mode,
                                 Vec3 limbAxis, DeadZone zone) {
        int n = data.size();
        double[][] s = new double[4][n];
        mode.netInputs(data.inputs(), n, limbAxis, s);
        double[] turns = new double[n];
        double[] o = new double[4];
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < 4; c++) {
                o[c] = outputs[c][i];
            }
            unitOutput(o, s[0][i], s[1][i], s[2][i], s[3][i], limbAxis, target);
            zone.applyToOutput(o, s[0][i], s[1][i], s[2][i], s[3][i], limbAxis, target);
            turns[i] = turn(o, s[0][i], s[1][i], s[2][i], s[3][i], limbAxis, target);
        }
        return turns;
    }

    /**
     * {@link #evaluate(PatternSet, double[][], TargetKind, TargetHemisphere, InputMode, Vec3, double, DeadZone)} on
     * the patterns of {@code data} whose validity is {@code valid} only (with their outputs): what a change aimed at
     * one class costs the other.
     */
    public static ErrorReport evaluateClass(PatternSet data, double[][] outputs, boolean valid, TargetKind target,
                                            TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                            double thresholdDeg, DeadZone zone) {
        boolean[] mine = new boolean[data.size()];
        for (int i = 0; i < mine.length; i++) {
            mine[i] = data.valid(i) == valid;
        }
        return evaluateWhere(data, outputs, mine, target, hemisphere, mode, limbAxis, thresholdDeg, zone);
    }

    /**
     * {@link #evaluate(PatternSet, double[][], TargetKind, TargetHemisphere, InputMode, Vec3, double, DeadZone)} on
     * the patterns {@code i} of {@code data} with {@code where[i]} only (with their outputs).
     */
    public static ErrorReport evaluateWhere(PatternSet data, double[][] outputs, boolean[] where, TargetKind target,
                                            TargetHemisphere hemisphere, InputMode mode, Vec3 limbAxis,
                                            double thresholdDeg, DeadZone zone) {
        if (where.length != data.size()) {
            throw new IllegalArgumentException("a mask of " + where.length + " for " + data.size() + " patterns");
        }
        int n = 0;
        for (boolean w : where) {
            n += w ? 1 : 0;
        }
        PatternSet.Builder b = new PatternSet.Builder(n);
        double[][] o = new double[4][n];
        for (int i = 0, k = 0; i < data.size(); i++) {
            if (where[i]) {
                b.add(data.input(i).toArray(), data.target(i).toArray(), data.valid(i));
                for (int c = 0; c < 4; c++) {
                    o[c][k] = outputs[c][i];
                }
                k++;
            }
        }
        return evaluate(b.build(), o, target, hemisphere, mode, limbAxis, thresholdDeg, zone);
    }

    private static double mean(double sum, int n) {
        return n == 0 ? Double.NaN : sum / n;
    }

    /**
     * {@code min(|o - t|, |o + t|)}: the 4-D distance from {@code o[0..3]} to the nearer of {@code t} and
     * {@code -t}, the two quaternions of one rotation.
     */
    public static double distance4d(double[] o, double tw, double tx, double ty, double tz) {
        double mw = o[0] - tw, mx = o[1] - tx, my = o[2] - ty, mz = o[3] - tz;
        double pw = o[0] + tw, px = o[1] + tx, py = o[2] + ty, pz = o[3] + tz;
        return Math.sqrt(Math.min(mw * mw + mx * mx + my * my + mz * mz, pw * pw + px * px + py * py + pz * pz));
    }

    /**
     * Writes {@code p v p*} to {@code out}: for a unit {@code p} the rotation of {@code v}, for any other the
     * rotation scaled by {@code |p|^2} (what applying an unnormalised output does to the limb).
     */
    static void sandwich(double[] p, Vec3 v, double[] out) {
        double w = p[0], x = p[1], y = p[2], z = p[3];
        double vx = v.x(), vy = v.y(), vz = v.z();
        double uu = x * x + y * y + z * z, uv = x * vx + y * vy + z * vz, a = w * w - uu;
        out[0] = a * vx + 2 * uv * x + 2 * w * (y * vz - z * vy);
        out[1] = a * vy + 2 * uv * y + 2 * w * (z * vx - x * vz);
        out[2] = a * vz + 2 * uv * z + 2 * w * (x * vy - y * vx);
    }

    /**
     * Writes to {@code out[0..3]} the network-corrected orientation for the unit output {@code o} (see
     * {@link #unitOutput}) and the input {@code q} fed to the network as itself: {@code o q} for target
     * {@code correction}, {@code o} for {@code corrected}, {@code between(u, b^) q} for {@code endpoint}.
     */
    public static void networkCorrected(double[] o, double qw, double qx, double qy, double qz, Vec3 limbAxis,
                                        TargetKind target, double[] out) {
        networkCorrected(o, qw, qx, qy, qz, qw, qx, qy, qz, limbAxis, target, out);
    }

    /**
     * Writes to {@code out[0..3]} the network-corrected orientation for the unit output {@code o} of a network fed
     * {@code s} for the input {@code q} ({@code s = q}, or its swing): the correction is {@code k = o} (target
     * {@code correction}), {@code k = o s*} (target {@code corrected}) or {@code k = between(u, b^)}
     * ({@code endpoint}, {@link #endpointCorrection}), applied as {@code k q}. When {@code s = +-q} the corrected
     * orientation of target {@code corrected} is {@code o} itself (the same rotation as {@code o s* q}, without
     * its rounding), so both input modes agree bit for bit where the swing is the input. The single-query and
     * batch correction paths use it too, so that all apply a network the same way. {@code out} may not alias
     * {@code o}.
     */
    public static void networkCorrected(double[] o, double qw, double qx, double qy, double qz, double sw, double sx,
                                        double sy, double sz, Vec3 limbAxis, TargetKind target, double[] out) {
        if (target == TargetKind.CORRECTION) {
            QuaternionArrays.multiply(o[0], o[1], o[2], o[3], qw, qx, qy, qz, out, 0);
        } else if (target == TargetKind.ENDPOINT) {
            endpointCorrection(o, sw, sx, sy, sz, limbAxis, out);
            QuaternionArrays.multiply(out[0], out[1], out[2], out[3], qw, qx, qy, qz, out, 0);
        } else if ((sw == qw && sx == qx && sy == qy && sz == qz) || (sw == -qw && sx == -qx && sy == -qy && sz == -qz)) {
            System.arraycopy(o, 0, out, 0, 4);
        } else {
            double[] k = new double[4];
            QuaternionArrays.multiply(o[0], o[1], o[2], o[3], sw, -sx, -sy, -sz, k, 0); // k = o s*
            QuaternionArrays.multiply(k[0], k[1], k[2], k[3], qw, qx, qy, qz, out, 0);
        }
    }

    /**
     * Writes to {@code k[0..3]} the correction of an {@code endpoint} network's unit output {@code o} (see
     * {@link #unitOutput}) for the network input {@code p}: {@code between(u, b^)}, the minimal rotation taking the
     * limb endpoint {@code u = p a p*} to the output's direction {@code b^ = (o.x, o.y, o.z)}, by the arithmetic
     * of the exact correction ({@link QuaternionArrays#between}). The identity, exactly, when {@code b^ = u}.
     * {@code k} may not alias {@code o}.
     */
    public static void endpointCorrection(double[] o, double pw, double px, double py, double pz, Vec3 limbAxis,
                                          double[] k) {
        QuaternionArrays.rotate(pw, px, py, pz, limbAxis.x(), limbAxis.y(), limbAxis.z(), k, 0);
        QuaternionArrays.between(k[0], k[1], k[2], o[1], o[2], o[3], k, 0);
    }

    /**
     * The angle in radians by which the network's correction turns, for the unit output {@code o} and the
     * network's input {@code p} (the orientation, or its swing in swing mode): the rotation angle of {@code o}
     * (target {@code correction}), the angle between {@code o} and {@code p} (target {@code corrected}), or the
     * rotation angle of {@link #endpointCorrection} (target {@code endpoint}: the angle between the limb endpoint
     * and the output's direction). Above the threshold the network classifies the input invalid.
     */
    public static double turn(double[] o, double pw, double px, double py, double pz, Vec3 limbAxis,
                              TargetKind target) {
        if (target == TargetKind.CORRECTION) {
            return correctionAngle(o);
        }
        if (target == TargetKind.ENDPOINT) {
            double[] k = new double[4];
            endpointCorrection(o, pw, px, py, pz, limbAxis, k);
            return correctionAngle(k);
        }
        return QuaternionArrays.geodesicAngle(o[0], o[1], o[2], o[3], pw, px, py, pz);
    }

    /** The rotation angle {@code 2 atan2(|v|, |w|)} of the unit quaternion {@code k = (w, v)}. */
    private static double correctionAngle(double[] k) {
        return 2 * Math.atan2(Math.sqrt(k[1] * k[1] + k[2] * k[2] + k[3] * k[3]), Math.abs(k[0]));
    }

    /**
     * Makes the raw output {@code o} of a network fed {@code p} the unit output the metrics apply, in place: for
     * targets {@code correction} and {@code corrected} {@code o} normalised ({@link #unitOrIdentity}); for
     * {@code endpoint} {@code (0, b^)}, {@code b^} the output's {@code (x, y, z)} normalised as
     * {@link QuaternionArrays#normalizeInPlace} does it, or, when that is zero or not finite, the limb endpoint
     * {@code u = p a p*} (so that the correction is the identity, as a zero output's is for the others).
     */
    public static void unitOutput(double[] o, double pw, double px, double py, double pz, Vec3 limbAxis,
                                  TargetKind target) {
        if (target != TargetKind.ENDPOINT) {
            unitOrIdentity(o);
            return;
        }
        double x = o[1], y = o[2], z = o[3];
        double n = Math.sqrt(x * x + y * y + z * z);
        o[0] = 0;
        if (n > 0 && Double.isFinite(n)) {
            double inv = 1 / n;
            o[1] = x * inv;
            o[2] = y * inv;
            o[3] = z * inv;
        } else {
            QuaternionArrays.rotate(pw, px, py, pz, limbAxis.x(), limbAxis.y(), limbAxis.z(), o, 1);
        }
    }

    /** Normalises {@code o} in place; a zero or non-finite quaternion becomes the identity. */
    public static void unitOrIdentity(double[] o) {
        double norm = QuaternionArrays.normalizeInPlace(o, 0);
        if (!(norm > 0) || !Double.isFinite(norm)) {
            o[0] = 1;
            o[1] = 0;
            o[2] = 0;
            o[3] = 0;
        }
    }
}
