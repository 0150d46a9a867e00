package org.evojoint.gui.track;

import java.nio.file.Path;
import java.util.Objects;

import org.evojoint.constraint.Joint;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.OrientationCsv;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * An orientation track (the CSV that {@code evojoint correct --in} reads) corrected frame by frame, exactly and by a
 * network, through the core's batch path ({@link NetworkCorrector#compare(double[][], int, CorrectionComparison[])}):
 * the numbers of each frame are those {@code correct --in} writes for its row. Each row is normalised as
 * {@code correct --in} normalises it ({@link Quaternion#normalize()}). Immutable.
 */
public final class Track {

    private final Path source;
    private final NetFile net;
    private final String netName;
    private final boolean normalize;
    private final CorrectionComparison[] frames;
    private final Vec3 axis;

    private Track(Path source, NetFile net, String netName, boolean normalize, CorrectionComparison[] frames) {
        this.source = source;
        this.net = net;
        this.netName = netName;
        this.normalize = normalize;
        this.frames = frames;
        this.axis = net.limbAxis();
    }

    /**
     * The rows of {@code csv}, read from {@code source} with {@code normalize}, corrected by {@code net}, which
     * warnings call {@code netName}.
     */
    public static Track of(Path source, OrientationCsv csv, NetFile net, String netName, boolean normalize) {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(net, "net");
        Objects.requireNonNull(netName, "netName");
        int n = csv.size();
        double[][] q = new double[4][n];
        for (int i = 0; i < n; i++) {
            double[] r = csv.q()[i];
            Quaternion u = new Quaternion(r[0], r[1], r[2], r[3]).normalize();
            q[0][i] = u.w();
            q[1][i] = u.x();
            q[2][i] = u.y();
            q[3][i] = u.z();
        }
        CorrectionComparison[] out = new CorrectionComparison[n];
        new NetworkCorrector(net).compare(q, n, out);
        return new Track(source, net, netName, normalize, out);
    }

    /** Reads {@code source} (refusing quaternions off unit length unless {@code normalize}) and corrects it. */
    public static Track read(Path source, NetFile net, String netName, boolean normalize) {
        return of(source, OrientationCsv.read(source, normalize), net, netName, normalize);
    }

    public Path source() {
        return source;
    }

    public NetFile net() {
        return net;
    }

    /** The net's name in warnings: its file, or its label when it exists only in memory. */
    public String netName() {
        return netName;
    }

    /** Whether rows off unit length were accepted (and normalised), as {@code correct --normalize}. */
    public boolean normalize() {
        return normalize;
    }

    public Joint joint() {
        return net.joint();
    }

    public int size() {
        return frames.length;
    }

    /** Frame {@code i}'s comparison, as {@code correct --in} writes it for row {@code i}. */
    public CorrectionComparison frame(int i) {
        return frames[i];
    }

    /** The limb endpoint of frame {@code i} as recorded. */
    public Vec3 rawEndpoint(int i) {
        return frames[i].input().rotate(axis);
    }

    /** The limb endpoint of frame {@code i} exactly corrected. */
    public Vec3 exactEndpoint(int i) {
        return frames[i].exact().corrected().rotate(axis);
    }

    /** The limb endpoint of frame {@code i} corrected by the network. */
    public Vec3 networkEndpoint(int i) {
        return frames[i].netCorrected().rotate(axis);
    }

    /** How far the exact correction of frame {@code i} turns, in degrees (0 for a valid frame). */
    public double correctionDeg(int i) {
        return Math.toDegrees(frames[i].exact().angle());
    }

    /** The network's error on frame {@code i}: the angle between its and the exact corrected orientation, degrees. */
    public double networkErrorDeg(int i) {
        return frames[i].angleDeg();
    }

    /** The number of invalid frames. */
    public int invalidCount() {
        int k = 0;
        for (CorrectionComparison c : frames) {
            k += c.exact().valid() ? 0 : 1;
        }
        return k;
    }
}
