package org.evojoint.cli;

import java.nio.file.Path;
import java.util.List;

import org.evojoint.constraint.Joint;
import org.evojoint.dataset.OrientationCsv;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.QueryEvaluator;
import org.evojoint.quaternion.Quaternion;

/**
 * {@code evojoint correct NET.json --in FILE.csv --out OUT.csv}: every orientation of a file corrected by the
 * network and exactly. Each input row is written back as it was, followed by the columns {@value #ADDED}: the
 * network-corrected orientation, the exact corrected orientation, the angle in degrees between them, the limb
 * endpoint distance between them, the input's validity and the network's classification (1 for invalid), as the
 * single-orientation command reports them.
 */
final class BatchCorrection {

    static final String ADDED = "net_w,net_x,net_y,net_z,exact_w,exact_x,exact_y,exact_z,angle_deg,"
            + "endpoint_distance,valid,net_invalid";

    /**
     * What a run found.
     *
     * @param rows             orientations corrected
     * @param invalid          of them, outside the constraint
     * @param scaled           of them, normalised from off unit length
     * @param meanAngleDeg     mean angle between the network-corrected and the exact corrected orientation
     * @param maxAngleDeg      the largest such angle
     * @param meanDistance     mean limb endpoint distance between them (the mean Pythagorean error)
     * @param misclassified    rows the network classifies otherwise than their validity
     */
    record Summary(int rows, int invalid, int scaled, double meanAngleDeg, double maxAngleDeg, double meanDistance,
                   int misclassified) {
    }

    private BatchCorrection() {
    }

    static Summary run(NetFile nf, Path in, Path out, boolean normalize) {
        OrientationCsv file = OrientationCsv.read(in, normalize);
        List<String> taken = file.columns();
        for (String c : ADDED.split(",")) {
            if (taken.contains(c)) {
                throw new InputFileException(in, "line 1: the header already has a column " + c
                        + " (is it the output of an earlier correction?)");
            }
        }
        QueryEvaluator query = nf.network().newQuery();
        Joint joint = nf.joint();
        CorrectionComparison[] results = new CorrectionComparison[file.size()];
        int invalid = 0, misclassified = 0;
        double angles = 0, maxAngle = 0, distances = 0;
        for (int i = 0; i < results.length; i++) {
            double[] q = file.q()[i];
            // normalised as the single-orientation command normalises, so that both give the same numbers
            Quaternion u = new Quaternion(q[0], q[1], q[2], q[3]).normalize();
            CorrectionComparison c = CorrectionComparison.of(nf, u, query, joint);
            results[i] = c;
            invalid += c.exact().valid() ? 0 : 1;
            misclassified += c.networkInvalid() == c.exact().valid() ? 1 : 0;
            angles += c.angleDeg();
            maxAngle = Math.max(maxAngle, c.angleDeg());
            distances += c.endpointDistance();
        }
        AtomicFiles.writeText(out, w -> {
            w.write(file.header());
            w.write(',');
            w.write(ADDED);
            w.write('\n');
            StringBuilder line = new StringBuilder(512);
            for (int i = 0; i < results.length; i++) {
                CorrectionComparison c = results[i];
                line.setLength(0);
                line.append(file.rows().get(i));
                append(line, c.netCorrected());
                append(line, c.exact().corrected());
                line.append(',').append(c.angleDeg()).append(',').append(c.endpointDistance())
                        .append(',').append(c.exact().valid() ? 1 : 0).append(',').append(c.networkInvalid() ? 1 : 0);
                w.append(line).append('\n');
            }
        });
        int n = results.length;
        return new Summary(n, invalid, file.scaled(), angles / n, maxAngle, distances / n, misclassified);
    }

    private static void append(StringBuilder line, Quaternion q) {
        line.append(',').append(q.w()).append(',').append(q.x()).append(',').append(q.y()).append(',').append(q.z());
    }
}
