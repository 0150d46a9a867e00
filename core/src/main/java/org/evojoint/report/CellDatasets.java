package org.evojoint.report;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.dataset.Split;
import org.evojoint.io.InputFileException;

/**
 * The datasets of a report's cells, generated again from each cell's configuration (datasets are deterministic
 * in it), so that a reduced copy of a sweep without {@code dataset.csv} gives the same report. Where the cell's
 * {@code dataset.csv} is there, the generated dataset is checked against it and a difference is refused: the
 * report would otherwise describe data the cell was not run on. Each cell's dataset and training-split PCAs are
 * computed once.
 */
public final class CellDatasets {

    private final Map<String, Dataset> datasets = new HashMap<>();
    private final Map<String, Pca> pcas = new HashMap<>();

    /** The dataset of {@code cell}, generated from its configuration and checked against its file if any. */
    public Dataset dataset(CellResult cell) {
        return datasets.computeIfAbsent(cell.id(), id -> generate(cell));
    }

    /** The PCA of {@code cell}'s training inputs under {@code convention}. */
    public Pca trainingPca(CellResult cell, PcaConvention convention) {
        return pcas.computeIfAbsent(cell.id() + "/" + convention.label(),
                k -> Pca.of(dataset(cell).train(), convention));
    }

    /** {@code cell}'s dataset generated from its configuration, checked against its {@code dataset.csv} if any. */
    public static Dataset generate(CellResult cell) {
        Dataset d = DatasetGenerator.generate(cell.config().joint(), cell.config().dataset());
        Path file = cell.dir().resolve("dataset.csv");
        if (Files.isRegularFile(file) && !sameSplits(d, DatasetCsv.read(file))) {
            throw new InputFileException(file, "is not the dataset its config.json generates; the report"
                    + " regenerates datasets from the configuration and would describe other data");
        }
        return d;
    }

    /** Whether the two datasets hold the same patterns in every split (a file does not record exclusions). */
    public static boolean sameSplits(Dataset a, Dataset b) {
        for (Split s : Split.values()) {
            if (!a.split(s).equals(b.split(s))) {
                return false;
            }
        }
        return true;
    }
}
