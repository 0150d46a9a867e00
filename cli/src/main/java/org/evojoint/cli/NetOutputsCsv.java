package org.evojoint.cli;

import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.Split;
import org.evojoint.io.AtomicFiles;

/**
 * The raw outputs of {@code evojoint eval --out}: header {@value #HEADER}, one row per pattern in the dataset
 * file's order, numbers in full precision ({@code Double.toString}, which reads back to the same bits).
 */
final class NetOutputsCsv {

    static final String HEADER = "split,in_w,in_x,in_y,in_z,net_w,net_x,net_y,net_z";

    private NetOutputsCsv() {
    }

    /** {@code outputs.get(split)[c][i]}: output component {@code c} of the split's {@code i}-th pattern. */
    static void write(Path out, DatasetCsv.FileOrder file, Map<Split, double[][]> outputs) {
        Dataset d = file.dataset();
        AtomicFiles.writeText(out, w -> {
            w.write(HEADER);
            w.write('\n');
            Map<Split, Integer> next = new EnumMap<>(Split.class);
            StringBuilder line = new StringBuilder(256);
            for (int r = 0; r < file.size(); r++) {
                Split s = file.split(r);
                int i = next.merge(s, 1, Integer::sum) - 1;
                double[][] in = d.split(s).inputs(), o = outputs.get(s);
                line.setLength(0);
                line.append(s.label());
                for (int c = 0; c < 4; c++) {
                    line.append(',').append(in[c][i]);
                }
                for (int c = 0; c < 4; c++) {
                    line.append(',').append(o[c][i]);
                }
                w.append(line).append('\n');
            }
        });
    }
}
