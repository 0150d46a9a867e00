package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@link DatasetCsv#readWithOrder}: the same dataset as {@link DatasetCsv#read}, plus each row's split. */
class DatasetCsvFileOrderTest {

    @TempDir
    Path dir;

    @Test
    void interleavedSplitsKeepTheirFileOrder() throws Exception {
        Path f = Files.writeString(dir.resolve("mixed.csv"), DatasetCsv.HEADER + "\n"
                + "test,1,0,0,0,1,0,0,0,1\n"
                + "train,0,1,0,0,1,0,0,0,0\n"
                + "\n"
                + "test,0,0,1,0,1,0,0,0,1\n"
                + "validation,0,0,0,1,1,0,0,0,0\n"
                + "train,0.6,0.8,0,0,1,0,0,0,0\n");

        DatasetCsv.FileOrder order = DatasetCsv.readWithOrder(f);

        List<Split> splits = new ArrayList<>();
        for (int r = 0; r < order.size(); r++) {
            splits.add(order.split(r));
        }
        assertThat(splits).containsExactly(Split.TEST, Split.TRAIN, Split.TEST, Split.VALIDATION, Split.TRAIN);
        assertThat(order.dataset()).isEqualTo(DatasetCsv.read(f));
        assertThat(order.dataset().test().input(1).y()).isEqualTo(1.0);
        assertThat(order.dataset().train().input(1).w()).isEqualTo(0.6);
    }

    @Test
    void aWrittenDatasetIsInSplitOrder() throws Exception {
        Dataset d = DatasetGenerator.generate(Fixtures.CONE_20, Fixtures.swing(5, 3, 4, 9));
        Path f = dir.resolve("d.csv");
        DatasetCsv.write(d, f);

        DatasetCsv.FileOrder order = DatasetCsv.readWithOrder(f);

        assertThat(order.size()).isEqualTo(12);
        assertThat(order.split(0)).isEqualTo(Split.TRAIN);
        assertThat(order.split(5)).isEqualTo(Split.VALIDATION);
        assertThat(order.split(11)).isEqualTo(Split.TEST);
        assertThat(order.dataset()).isEqualTo(d);
    }
}
