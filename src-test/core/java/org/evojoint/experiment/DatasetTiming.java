package org.evojoint.experiment;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;

/**
 * The measurement docs/evolution.md quotes: generating a configuration's dataset against reading it back from
 * its CSV, in one JVM, 21 rounds after a warm-up, medians. Run with the configuration file as argument.
 */
public final class DatasetTiming {

    private DatasetTiming() {
    }

    public static void main(String[] args) throws Exception {
        RunConfig rc = ConfigReader.read(Path.of(args[0]));
        Path csv = Files.createTempFile("evojoint-timing", ".csv");
        try {
            Dataset d = DatasetGenerator.generate(rc.joint(), rc.dataset());
            DatasetCsv.write(d, csv);
            int n = 21;
            double[] generate = new double[n], read = new double[n];
            for (int round = -1; round < n; round++) { // round -1 warms up
                long t0 = System.nanoTime();
                Dataset g = DatasetGenerator.generate(rc.joint(), rc.dataset());
                long t1 = System.nanoTime();
                Dataset r = DatasetCsv.read(csv);
                long t2 = System.nanoTime();
                if (!r.train().equals(g.train()) || !r.validation().equals(g.validation())
                        || !r.test().equals(g.test())) {
                    throw new AssertionError("the file does not hold the generated dataset");
                }
                if (round >= 0) {
                    generate[round] = (t1 - t0) / 1e6;
                    read[round] = (t2 - t1) / 1e6;
                }
            }
            Arrays.sort(generate);
            Arrays.sort(read);
            System.out.printf(Locale.ROOT,
                    "%s: %d patterns, %d bytes; generate %.1f ms, read %.1f ms (medians of %d)%n",
                    args[0], d.totalSize(), Files.size(csv), generate[n / 2], read[n / 2], n);
        } finally {
            Files.delete(csv);
        }
    }
}
