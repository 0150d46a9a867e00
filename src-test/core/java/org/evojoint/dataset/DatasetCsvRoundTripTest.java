package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Writing then reading a dataset file gives back every bit. */
class DatasetCsvRoundTripTest {

    @TempDir
    Path dir;

    private static void assertSameSplits(Dataset back, Dataset d) {
        for (Split s : Split.values()) {
            assertThat(back.split(s)).as(s.label()).isEqualTo(d.split(s));
        }
    }

    @Test
    void generatedDatasetsRoundTripExactly() {
        for (String sample : List.of(Samples.REGULAR, Samples.IRREGULAR)) {
            RunConfig c = ConfigReader.read(Samples.file(sample));
            Dataset d = DatasetGenerator.generate(c.joint(), c.dataset());
            Path f = dir.resolve(sample + ".csv");

            DatasetCsv.write(d, f);
            Dataset back = DatasetCsv.read(f);

            assertSameSplits(back, d);
            assertThat(back.totalSize()).isEqualTo(2500);
        }
    }

    @Test
    void awkwardDoublesRoundTripBitForBit() {
        double h = Math.sqrt(0.5);
        double[][] in = {{1, -0.0, h, 0.1, Math.nextUp(0.5)}, {0, 1, -h, 0.2, 0.5}, {0.0, -0.0, 0, 0.3, 0.5},
                         {-0.0, 0, 0, Math.sqrt(1 - 0.14), Math.nextDown(0.5)}};
        double[][] out = {{Double.MIN_VALUE, -Double.MAX_VALUE, 1e-300, -0.0, 1 / 3.0},
                          {Double.MAX_VALUE, 4.9e-324, -1e300, 0.1 + 0.2, 2 / 3.0},
                          {Math.PI, -Math.E, 123456789.123456789, Math.ulp(1.0), 0},
                          {-1, 1, 0.5, -0.5, 1e-17}};
        boolean[] valid = {true, false, true, false, false};
        PatternSet set = PatternSet.of(in, out, valid);
        Dataset d = new Dataset(Map.of(Split.TRAIN, set, Split.VALIDATION, set, Split.TEST, PatternSet.empty()),
                Map.of());
        Path f = dir.resolve("awkward.csv");

        DatasetCsv.write(d, f);
        Dataset back = DatasetCsv.read(f);

        assertSameSplits(back, d);
        assertThat(Double.doubleToRawLongBits(back.train().input(1).w())).isEqualTo(Double.doubleToRawLongBits(-0.0));
        assertThat(back.train().target(1).x()).isEqualTo(Double.MIN_VALUE);
    }

    @Test
    void fileStartsWithTheExactHeaderAndHasOneLinePerPattern() throws Exception {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(7, 3, 2, 9));
        Path f = dir.resolve("d.csv");

        DatasetCsv.write(d, f);
        List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);

        assertThat(lines.get(0)).isEqualTo("split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid");
        assertThat(lines).hasSize(1 + 12);
        assertThat(lines.subList(1, 8)).allMatch(l -> l.startsWith("train,"));
        assertThat(lines.subList(8, 11)).allMatch(l -> l.startsWith("validation,"));
        assertThat(lines.subList(11, 13)).allMatch(l -> l.startsWith("test,"));
        assertThat(lines.subList(1, 13)).allMatch(l -> l.split(",", -1).length == 10)
                .allMatch(l -> l.endsWith(",0") || l.endsWith(",1"));
        String first = lines.get(1);
        String[] f0 = first.split(",");
        assertThat(Double.parseDouble(f0[1])).isEqualTo(d.train().input(0).w());
        assertThat(f0[9]).isEqualTo(d.train().valid(0) ? "1" : "0");
        assertThat(Files.readString(f)).endsWith("\n").doesNotContain("\r");
    }

    @Test
    void writerAndFileAgree() throws Exception {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(20, 5, 5, 10));
        StringWriter w = new StringWriter();
        Path f = dir.resolve("d.csv");

        DatasetCsv.write(d, w);
        DatasetCsv.write(d, f);

        assertThat(Files.readString(f, StandardCharsets.UTF_8)).isEqualTo(w.toString());
    }

    @Test
    void writingIsAtomicAndLeavesNoTemporaryFiles() throws Exception {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(50, 10, 10, 12));
        Path f = dir.resolve("sub").resolve("d.csv");

        DatasetCsv.write(d, f);
        DatasetCsv.write(DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(5, 1, 1, 13)), f); // replaces

        try (Stream<Path> files = Files.list(f.getParent())) {
            assertThat(files).containsExactly(f);
        }
        assertThat(DatasetCsv.read(f).totalSize()).isEqualTo(7);
    }

    @Test
    void blankLinesAndByteOrderMarkAreTolerated() throws Exception {
        Path f = dir.resolve("bom.csv");
        Files.writeString(f, "\uFEFF" + DatasetCsv.HEADER + "\n\ntest,1,0,0,0,1,0,0,0,1\n\n", StandardCharsets.UTF_8);

        Dataset d = DatasetCsv.read(f);

        assertThat(d.test().size()).isEqualTo(1);
        assertThat(d.train().size()).isZero();
        assertThat(d.test().valid(0)).isTrue();
    }
}
