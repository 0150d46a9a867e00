package org.evojoint.dataset;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.evojoint.constraint.Joint;
import org.evojoint.io.InputFileException;
import org.evojoint.io.TextInput;

/**
 * A CSV file of orientations to correct, such as a joint's track exported from an animation: a header naming the
 * columns, among them {@code w, x, y, z} (or the dataset file's {@code in_w, in_x, in_y, in_z}), and one
 * orientation per row. Other columns (a frame number, a joint name) are kept as they are, so that the rows can be
 * written back with results appended. Fields are separated by commas and not quoted; blank lines are skipped.
 *
 * @param header the header line as read
 * @param rows   the non-blank rows as read
 * @param lines  each row's line number in the file (the header is line 1)
 * @param q      the orientations as written, {@code q[row] = {w, x, y, z}}: of unit length within
 *               {@link Joint#UNIT_TOLERANCE}, or of any non-zero length with {@code normalize}; users normalise
 *               them, as the single-orientation command does
 * @param scaled the rows whose quaternion was normalised (only with {@code normalize})
 */
public record OrientationCsv(String header, List<String> rows, int[] lines, double[][] q, int scaled) {

    private static final List<List<String>> NAMES = List.of(List.of("w", "x", "y", "z"),
            List.of("in_w", "in_x", "in_y", "in_z"));

    public OrientationCsv {
        rows = List.copyOf(rows);
    }

    public int size() {
        return rows.size();
    }

    /** The header's column names, trimmed. */
    public List<String> columns() {
        return Arrays.stream(header.split(",", -1)).map(String::trim).toList();
    }

    /**
     * Reads {@code path}. A quaternion off unit length (beyond {@link Joint#UNIT_TOLERANCE}) is refused unless
     * {@code normalize}, and counted in {@link #scaled} when it is allowed.
     */
    public static OrientationCsv read(Path path, boolean normalize) {
        return TextInput.read(path, r -> {
            String header = TextInput.header(r);
            if (header == null || header.isBlank()) {
                throw new InputFileException(path, "the file is empty (expected a header with columns w,x,y,z)");
            }
            List<String> cols = Arrays.stream(header.split(",", -1)).map(String::trim).toList();
            int[] at = columns(path, cols);
            List<String> rows = new ArrayList<>();
            List<double[]> qs = new ArrayList<>();
            List<Integer> lineNos = new ArrayList<>();
            int scaled = 0, lineNo = 1;
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                String[] f = line.split(",", -1);
                if (f.length != cols.size()) {
                    throw new InputFileException(path, "line " + lineNo + ": expected " + cols.size()
                            + " fields as in the header, got " + f.length);
                }
                double[] q = new double[4];
                for (int c = 0; c < 4; c++) {
                    q[c] = number(path, lineNo, cols.get(at[c]), f[at[c]]);
                }
                double norm = Math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
                if (norm == 0) {
                    throw new InputFileException(path, "line " + lineNo
                            + ": the quaternion is zero, which is no rotation");
                }
                if (Math.abs(norm - 1) > Joint.UNIT_TOLERANCE) {
                    if (!normalize) {
                        throw new InputFileException(path, "line " + lineNo + ": the quaternion is not of unit length"
                                + " (norm " + norm + "); pass --normalize to normalise it");
                    }
                    scaled++;
                }
                rows.add(line.endsWith("\r") ? line.substring(0, line.length() - 1) : line);
                qs.add(q);
                lineNos.add(lineNo);
            }
            if (rows.isEmpty()) {
                throw new InputFileException(path, "the file has no orientations, only a header");
            }
            return new OrientationCsv(header.strip(), rows, lineNos.stream().mapToInt(Integer::intValue).toArray(),
                    qs.toArray(new double[0][]), scaled);
        });
    }

    /** Where w, x, y and z are among the columns. */
    private static int[] columns(Path path, List<String> cols) {
        for (List<String> names : NAMES) {
            int[] at = new int[4];
            boolean all = true;
            for (int c = 0; c < 4; c++) {
                at[c] = cols.indexOf(names.get(c));
                if (at[c] >= 0 && cols.lastIndexOf(names.get(c)) != at[c]) {
                    throw new InputFileException(path, "line 1: the column " + names.get(c) + " appears twice");
                }
                all &= at[c] >= 0;
            }
            if (all) {
                return at;
            }
        }
        throw new InputFileException(path, "line 1: the header \"" + TextInput.abbreviate(String.join(",", cols))
                + "\" has no columns w, x, y, z (nor in_w, in_x, in_y, in_z)");
    }

    private static double number(Path path, int lineNo, String column, String field) {
        String s = field.trim();
        try {
            double d = Double.parseDouble(s);
            if (Double.isFinite(d)) {
                return d;
            }
        } catch (NumberFormatException e) {
            // reported below
        }
        throw new InputFileException(path, "line " + lineNo + ": " + column + " is not a finite number: \""
                + TextInput.abbreviate(s) + "\"");
    }
}
