package org.evojoint.correction;

import java.io.Writer;
import java.nio.file.Path;
import java.util.List;

import org.evojoint.dataset.OrientationCsv;
import org.evojoint.io.AtomicFiles;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;

/**
 * Every orientation of a CSV file ({@link OrientationCsv}) corrected by a network and exactly, written to another
 * CSV: each input row as it was, followed by the columns {@value #ADDED}: the network-corrected orientation, the
 * exact corrected orientation, the angle in degrees between them, the limb endpoint distance between them, the
 * input's validity (1 valid) and the network's classification (1 invalid), as the single-orientation comparison
 * ({@link NetworkCorrector#compare(Quaternion)}) gives them, bit for bit.
 *
 * <p>When the input already has a column of one of those names (a dataset file has {@code valid}), every added
 * column is prefixed with {@value #PREFIX}, as often as needed for none to clash, so that the output header
 * names each column once.
 *
 * <p>Streams: rows are read, corrected through the batch kernel and written {@value #CHUNK} at a time, so memory
 * stays constant whatever the file's size. The output is written atomically (a temporary file renamed at the
 * end); a malformed row stops the run with nothing written.
 */
public final class BatchCorrection {

    /** The columns appended to each row. */
    public static final String ADDED = "net_w,net_x,net_y,net_z,exact_w,exact_x,exact_y,exact_z,angle_deg,"
            + "endpoint_distance,valid,net_invalid";
    /** The prefix of the added columns when the input has a column of the same name. */
    public static final String PREFIX = "correct_";
    /** Rows read, corrected and written at a time. */
    public static final int CHUNK = 4096;

    private BatchCorrection() {
    }

    /**
     * What a run found.
     *
     * @param rows          orientations corrected
     * @param invalid       of them, outside the constraint
     * @param scaled        of them, normalised from off unit length
     * @param meanAngleDeg  mean angle between the network-corrected and the exact corrected orientation
     * @param maxAngleDeg   the largest such angle
     * @param meanDistance  mean limb endpoint distance between them (the mean Pythagorean error)
     * @param misclassified rows the network classifies otherwise than their validity
     * @param addedColumns  the names of the appended columns as written in the output header
     * @param outside       rows outside what the net was trained on ({@link TrainingDomain}): with a twist
     *                      about the limb outside its range, or {@code w < 0} for a net trained on {@code w >= 0}
     * @param twisted       of them, those with such a twist
     * @param negativeW     of them, those with {@code w < 0}
     * @param warning       the warning about them in one line, or null when there are none
     */
    public record Summary(int rows, int invalid, int scaled, double meanAngleDeg, double maxAngleDeg,
                          double meanDistance, int misclassified, String addedColumns, long outside, long twisted,
                          long negativeW, String warning) {
    }

    /** The added columns' names for an input with the given columns: {@link #ADDED}, prefixed where needed. */
    public static String addedColumns(List<String> inputColumns) {
        String prefix = "";
        for (boolean clash = true; clash; ) {
            clash = false;
            for (String c : ADDED.split(",")) {
                clash |= inputColumns.contains(prefix + c);
            }
            if (clash) {
                prefix += PREFIX;
            }
        }
        return prefix.isEmpty() ? ADDED : prefix + ADDED.replace(",", "," + prefix);
    }

    /**
     * Corrects every row of {@code in} with {@code net} into {@code out} (see the class comment); quaternions off
     * unit length are refused unless {@code normalize}. {@code netName} names the net in the warning.
     */
    public static Summary run(NetFile net, String netName, Path in, Path out, boolean normalize) {
        NetworkCorrector corrector = new NetworkCorrector(net);
        TrainingDomain.Counter domain = TrainingDomain.of(net).counter(net.limbAxis());
        double[] totals = new double[3]; // sum of angles, largest angle, sum of distances
        int[] counts = new int[2]; // invalid, misclassified
        String added;
        int rows, scaled;
        try (OrientationCsv.Reader reader = OrientationCsv.open(in, normalize)) {
            added = addedColumns(reader.columns());
            String header = reader.header() + "," + added;
            AtomicFiles.writeText(out, w -> {
                w.write(header);
                w.write('\n');
                OrientationCsv.Chunk chunk = new OrientationCsv.Chunk(CHUNK);
                double[][] unit = new double[4][CHUNK];
                CorrectionComparison[] results = new CorrectionComparison[CHUNK];
                StringBuilder line = new StringBuilder(512);
                for (int n; (n = reader.next(chunk)) > 0; ) {
                    normalise(chunk.q(), n, unit);
                    for (int i = 0; i < n; i++) {
                        domain.add(unit[0][i], unit[1][i], unit[2][i], unit[3][i]);
                    }
                    corrector.compare(unit, n, results);
                    for (int i = 0; i < n; i++) {
                        CorrectionComparison c = results[i];
                        counts[0] += c.exact().valid() ? 0 : 1;
                        counts[1] += c.networkInvalid() == c.exact().valid() ? 1 : 0;
                        totals[0] += c.angleDeg();
                        totals[1] = Math.max(totals[1], c.angleDeg());
                        totals[2] += c.endpointDistance();
                        line.setLength(0);
                        line.append(chunk.row(i));
                        append(line, c.netCorrected());
                        append(line, c.exact().corrected());
                        line.append(',').append(c.angleDeg()).append(',').append(c.endpointDistance())
                                .append(',').append(c.exact().valid() ? 1 : 0).append(',')
                                .append(c.networkInvalid() ? 1 : 0);
                        write(w, line);
                    }
                }
            });
            rows = reader.rowsRead();
            scaled = reader.scaled();
        }
        return new Summary(rows, counts[0], scaled, totals[0] / rows, totals[1], totals[2] / rows, counts[1], added,
                domain.outside(), domain.twisted(), domain.negativeW(), domain.warning(netName));
    }

    /**
     * Unit quaternions as the single-orientation command makes them ({@link Quaternion#normalize}), so that
     * both give the same numbers.
     */
    private static void normalise(double[][] q, int n, double[][] unit) {
        for (int i = 0; i < n; i++) {
            Quaternion u = new Quaternion(q[0][i], q[1][i], q[2][i], q[3][i]).normalize();
            unit[0][i] = u.w();
            unit[1][i] = u.x();
            unit[2][i] = u.y();
            unit[3][i] = u.z();
        }
    }

    private static void write(Writer w, StringBuilder line) throws java.io.IOException {
        line.append('\n');
        w.append(line);
    }

    private static void append(StringBuilder line, Quaternion q) {
        line.append(',').append(q.w()).append(',').append(q.x()).append(',').append(q.y()).append(',').append(q.z());
    }
}
