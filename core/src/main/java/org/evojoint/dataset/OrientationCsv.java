package org.evojoint.dataset;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.evojoint.constraint.Joint;
import org.evojoint.io.InputFileException;
import org.evojoint.io.TextInput;
import org.evojoint.quaternion.QuaternionArrays;

/**
 * A CSV file of orientations to correct, such as a joint's track exported from an animation: a header naming the
 * columns, among them {@code w, x, y, z} (or the dataset file's {@code in_w, in_x, in_y, in_z}), and one
 * orientation per row. Other columns (a frame number, a joint name) are kept as they are, so that the rows can be
 * written back with results appended. Fields are separated by commas and not quoted; blank lines are skipped,
 * before the header too.
 *
 * <p>{@link #open} reads a file of any size chunk by chunk ({@link Reader}); {@link #read} reads a whole file
 * into this record, for small files.
 *
 * @param header the header line as read
 * @param rows   the non-blank rows as read
 * @param lines  each row's line number in the file (the first line is line 1)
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
     * Reads all of {@code path}. A quaternion off unit length (beyond {@link Joint#UNIT_TOLERANCE}) is refused
     * unless {@code normalize}, and counted in {@link #scaled} when it is allowed.
     */
    public static OrientationCsv read(Path path, boolean normalize) {
        try (Reader r = open(path, normalize)) {
            Chunk c = new Chunk(1024);
            List<String> rows = new ArrayList<>();
            List<double[]> qs = new ArrayList<>();
            List<Integer> lineNos = new ArrayList<>();
            while (r.next(c) > 0) {
                for (int i = 0; i < c.size(); i++) {
                    rows.add(c.row(i));
                    qs.add(new double[] {c.q[0][i], c.q[1][i], c.q[2][i], c.q[3][i]});
                    lineNos.add(c.line(i));
                }
            }
            return new OrientationCsv(r.header(), rows, lineNos.stream().mapToInt(Integer::intValue).toArray(),
                    qs.toArray(new double[0][]), r.scaled());
        }
    }

    /** Opens {@code path} and reads its header; rows are then read with {@link Reader#next}. */
    public static Reader open(Path path, boolean normalize) {
        return new Reader(path, normalize);
    }

    /**
     * Rows read in one go: {@code q[c][i]}, component {@code c} of row {@code i}, component-major as the batch
     * kernel takes them. Reused from chunk to chunk, so memory stays constant however long the file is.
     */
    public static final class Chunk {
        private final double[][] q;
        private final String[] rows;
        private final int[] lines;
        private int size;

        public Chunk(int capacity) {
            if (capacity < 1) {
                throw new IllegalArgumentException("a chunk holds at least one row, got " + capacity);
            }
            q = new double[4][capacity];
            rows = new String[capacity];
            lines = new int[capacity];
        }

        public int capacity() {
            return rows.length;
        }

        /** Rows held now. */
        public int size() {
            return size;
        }

        /** The orientations as written, {@code [4][capacity()]}; the first {@link #size} columns are rows. */
        public double[][] q() {
            return q;
        }

        /** Row {@code i} as it was written (without its line end). */
        public String row(int i) {
            return rows[i];
        }

        /** Row {@code i}'s line number in the file. */
        public int line(int i) {
            return lines[i];
        }
    }

    /** A file being read: its header at once, then its rows chunk by chunk. Not thread-safe. */
    public static final class Reader implements AutoCloseable {
        private final Path path;
        private final boolean normalize;
        private final BufferedReader in;
        private final String header;
        private final List<String> columns;
        private final int[] at;
        private int lineNo;
        private int rowsRead;
        private int scaled;

        private Reader(Path path, boolean normalize) {
            this.path = path;
            this.normalize = normalize;
            this.in = TextInput.open(path);
            try {
                String h = TextInput.header(in);
                lineNo = 1;
                while (h != null && h.isBlank()) {
                    h = in.readLine();
                    lineNo++;
                }
                if (h == null) {
                    throw new InputFileException(path, "the file is empty (expected a header with columns w,x,y,z)");
                }
                header = h.strip();
                columns = Arrays.stream(h.split(",", -1)).map(String::trim).toList();
                at = columnsAt(path, lineNo, columns);
            } catch (IOException e) {
                close();
                throw TextInput.failure(path, e);
            } catch (RuntimeException e) {
                close();
                throw e;
            }
        }

        /** The header line as read (stripped). */
        public String header() {
            return header;
        }

        /** The header's column names, trimmed. */
        public List<String> columns() {
            return columns;
        }

        /** Rows read so far. */
        public int rowsRead() {
            return rowsRead;
        }

        /** Rows read so far whose quaternion is off unit length (only with {@code normalize}). */
        public int scaled() {
            return scaled;
        }

        /**
         * Fills {@code chunk} with the next rows, up to its capacity; returns how many (0 at the end of the file).
         *
         * @throws InputFileException for a malformed row (naming its line), or when the file has no rows at all
         */
        public int next(Chunk chunk) {
            chunk.size = 0;
            try {
                for (String line = null; chunk.size < chunk.capacity() && (line = in.readLine()) != null; ) {
                    lineNo++;
                    if (!line.isBlank()) {
                        parse(line, chunk);
                    }
                }
            } catch (IOException e) {
                throw TextInput.failure(path, e);
            }
            if (chunk.size == 0 && rowsRead == 0) {
                throw new InputFileException(path, "the file has no orientations, only a header");
            }
            return chunk.size;
        }

        private void parse(String line, Chunk chunk) {
            String[] f = line.split(",", -1);
            if (f.length != columns.size()) {
                throw new InputFileException(path, "line " + lineNo + ": expected " + columns.size()
                        + " fields as in the header, got " + f.length);
            }
            int i = chunk.size;
            for (int c = 0; c < 4; c++) {
                chunk.q[c][i] = number(path, lineNo, columns.get(at[c]), f[at[c]]);
            }
            double norm = QuaternionArrays.scaledNorm(chunk.q[0][i], chunk.q[1][i], chunk.q[2][i], chunk.q[3][i]);
            if (norm == 0) {
                throw new InputFileException(path, "line " + lineNo + ": the quaternion is zero, which is no rotation");
            }
            if (Math.abs(norm - 1) > Joint.UNIT_TOLERANCE) {
                if (!normalize) {
                    throw new InputFileException(path, "line " + lineNo + ": the quaternion is not of unit length"
                            + " (norm " + norm + "); pass --normalize to normalise it");
                }
                scaled++;
            }
            chunk.rows[i] = line.endsWith("\r") ? line.substring(0, line.length() - 1) : line;
            chunk.lines[i] = lineNo;
            chunk.size++;
            rowsRead++;
        }

        @Override
        public void close() {
            try {
                in.close();
            } catch (IOException ignored) {
                // nothing was written; a failure to close a file being read changes no result
            }
        }
    }

    /** Where w, x, y and z are among the columns of the header on line {@code headerLine}. */
    private static int[] columnsAt(Path path, int headerLine, List<String> cols) {
        for (List<String> names : NAMES) {
            int[] at = new int[4];
            boolean all = true;
            for (int c = 0; c < 4; c++) {
                at[c] = cols.indexOf(names.get(c));
                if (at[c] >= 0 && cols.lastIndexOf(names.get(c)) != at[c]) {
                    throw new InputFileException(path, "line " + headerLine + ": the column " + names.get(c)
                            + " appears twice");
                }
                all &= at[c] >= 0;
            }
            if (all) {
                return at;
            }
        }
        throw new InputFileException(path, "line " + headerLine + ": the header \""
                + TextInput.abbreviate(String.join(",", cols)) + "\" has no columns w, x, y, z (nor in_w, in_x, in_y,"
                + " in_z)");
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
