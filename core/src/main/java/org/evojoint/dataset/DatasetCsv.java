package org.evojoint.dataset;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.Map;

import org.evojoint.constraint.Joint;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.TextInput;

/**
 * The dataset file format: one CSV with every split, header
 * {@code split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid}. {@code split} is {@code train},
 * {@code validation} or {@code test}; {@code valid} is 1 or 0; numbers are written with
 * {@code Double.toString}, which reads back to the same bits. The file does not name the target kind or its
 * hemisphere; both are recognised from the patterns ({@link PatternSet#inferTarget()},
 * {@link PatternSet#inferTargetHemisphere(TargetKind)}), and the configuration that made it records them.
 */
public final class DatasetCsv {

    public static final String HEADER = "split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid";
    private static final String[] COLUMNS = HEADER.split(",");

    private DatasetCsv() {
    }

    /** Writes {@code dataset} to {@code path} atomically (replacing any existing file). */
    public static void write(Dataset dataset, Path path) {
        AtomicFiles.writeText(path, w -> write(dataset, w));
    }

    public static void write(Dataset dataset, Writer w) throws IOException {
        w.write(HEADER);
        w.write('\n');
        StringBuilder line = new StringBuilder(256);
        for (Split split : Split.values()) {
            PatternSet set = dataset.split(split);
            double[][] in = set.inputs(), out = set.targets();
            for (int i = 0; i < set.size(); i++) {
                line.setLength(0);
                line.append(split.label());
                for (int c = 0; c < 4; c++) {
                    line.append(',').append(in[c][i]);
                }
                for (int c = 0; c < 4; c++) {
                    line.append(',').append(out[c][i]);
                }
                line.append(',').append(set.valid(i) ? '1' : '0').append('\n');
                w.append(line);
            }
        }
    }

    /**
     * Reads a dataset file. Every problem (missing file, wrong header, a bad field, an input that is not a unit
     * quaternion) is an {@link InputFileException} naming the line.
     */
    public static Dataset read(Path path) {
        return read(path, null);
    }

    /**
     * Reads a dataset file like {@link #read(Path)} and also records the split of every pattern in file order,
     * for outputs that must follow the file row by row even when its splits are interleaved.
     */
    public static FileOrder readWithOrder(Path path) {
        FileOrder.Builder order = new FileOrder.Builder();
        Dataset d = read(path, order);
        return new FileOrder(d, order.build());
    }

    /**
     * A dataset and the split of each of its patterns in file order: the {@code r}-th pattern of the file is the
     * next unused pattern of {@code split(r)}. Immutable.
     */
    public static final class FileOrder {
        private final Dataset dataset;
        private final byte[] splits;

        private FileOrder(Dataset dataset, byte[] splits) {
            this.dataset = dataset;
            this.splits = splits;
        }

        public Dataset dataset() {
            return dataset;
        }

        /** The number of patterns. */
        public int size() {
            return splits.length;
        }

        /** The split of the {@code row}-th pattern of the file (0-based, counting patterns, not lines). */
        public Split split(int row) {
            return Split.values()[splits[row]];
        }

        private static final class Builder {
            private byte[] a = new byte[1024];
            private int n;

            void add(Split s) {
                if (n == a.length) {
                    a = Arrays.copyOf(a, 2 * n);
                }
                a[n++] = (byte) s.ordinal();
            }

            byte[] build() {
                return Arrays.copyOf(a, n);
            }
        }
    }

    private static Dataset read(Path path, FileOrder.Builder order) {
        Map<Split, PatternSet.Builder> builders = new EnumMap<>(Split.class);
        for (Split s : Split.values()) {
            builders.put(s, new PatternSet.Builder(1024));
        }
        TextInput.read(path, r -> {
            // blank lines are skipped everywhere, before the header too
            String header = TextInput.header(r);
            int lineNo = 1;
            while (header != null && header.isBlank()) {
                header = r.readLine();
                lineNo++;
            }
            if (header == null) {
                throw new InputFileException(path, "the file is empty (expected the header " + HEADER + ")");
            }
            if (!header.trim().equals(HEADER)) {
                throw new InputFileException(path, "line " + lineNo + ": unexpected header \""
                        + TextInput.abbreviate(header) + "\" (expected " + HEADER + ")");
            }
            double[] in = new double[4], out = new double[4];
            String line;
            while ((line = r.readLine()) != null) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                String[] f = line.split(",", -1);
                if (f.length != COLUMNS.length) {
                    throw new InputFileException(path, "line " + lineNo + ": expected " + COLUMNS.length
                            + " fields, got " + f.length);
                }
                Split split = Split.fromLabel(f[0].trim());
                if (split == null) {
                    throw new InputFileException(path, "line " + lineNo + ": unknown split \"" + TextInput.abbreviate(f[0])
                            + "\" (expected one of " + String.join(", ", Split.labels()) + ")");
                }
                for (int c = 0; c < 4; c++) {
                    in[c] = number(path, lineNo, f, 1 + c);
                    out[c] = number(path, lineNo, f, 5 + c);
                }
                double norm = Math.sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2] + in[3] * in[3]);
                if (Math.abs(norm - 1) > Joint.UNIT_TOLERANCE) {
                    throw new InputFileException(path, "line " + lineNo + ": the input is not a unit quaternion (norm "
                            + norm + ")");
                }
                String v = f[9].trim();
                if (!v.equals("0") && !v.equals("1")) {
                    throw new InputFileException(path, "line " + lineNo + ": valid must be 0 or 1, got \""
                            + TextInput.abbreviate(v) + "\"");
                }
                builders.get(split).add(in, out, v.equals("1"));
                if (order != null) {
                    order.add(split);
                }
            }
            return null;
        });
        Map<Split, PatternSet> sets = new EnumMap<>(Split.class);
        builders.forEach((s, b) -> sets.put(s, b.build()));
        return new Dataset(sets, Map.of());
    }

    private static double number(Path path, int lineNo, String[] f, int col) {
        String s = f[col].trim();
        try {
            double d = Double.parseDouble(s);
            if (!Double.isFinite(d)) {
                throw new NumberFormatException();
            }
            return d;
        } catch (NumberFormatException e) {
            throw new InputFileException(path, "line " + lineNo + ": " + COLUMNS[col] + " is not a finite number: \""
                    + TextInput.abbreviate(s) + "\"");
        }
    }
}
