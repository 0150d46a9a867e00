package org.evojoint.experiment;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.DigestOutputStream;
import java.security.MessageDigest;

import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.Split;
import org.evojoint.io.InputFileException;

/**
 * {@code dataset.csv} of a run directory: the run's generated dataset, written (atomically, in the
 * {@link DatasetCsv} format) when the run is created, so that resuming or viewing the run reads it instead of
 * generating it again. Its SHA-256 goes into every checkpoint, which is how a later reader knows the file is
 * the one the checkpointed results were computed with.
 */
final class RunDataset {

    static final String FILE = "dataset.csv";

    private RunDataset() {
    }

    /** A dataset and the SHA-256 of its file content. */
    record Loaded(Dataset data, String digest) {
    }

    /** Generates the configuration's dataset. */
    static Loaded generate(RunConfig config) {
        Dataset d = DatasetGenerator.generate(config.joint(), config.dataset());
        return new Loaded(d, digest(d));
    }

    /** Writes {@code data} to {@code file} atomically. */
    static void write(Loaded data, Path file) {
        DatasetCsv.write(data.data(), file);
    }

    /**
     * The dataset of the run in {@code dir}, checked against what the checkpoint recorded: read from
     * {@code dataset.csv} when the file is there (refused when its digest is not {@code expectedDigest} or its
     * split sizes are not the configuration's), generated again from the configuration when it is missing
     * (refused when the result is not the recorded dataset either). {@code rewrite}: whether to write a
     * regenerated dataset back (only a writer holding the lock may).
     */
    static Loaded load(Path dir, RunConfig config, String expectedDigest, boolean rewrite) {
        Path file = dir.resolve(FILE);
        if (!Files.exists(file)) {
            Loaded g = generate(config);
            if (!g.digest().equals(expectedDigest)) {
                throw new InputFileException(dir.resolve(EvolutionRun.CHECKPOINT), "was computed from another dataset"
                        + " than config.json generates (its dataset.csv is missing, so it cannot be resumed)");
            }
            if (rewrite) {
                write(g, file);
            }
            return g;
        }
        String actual = digest(file);
        if (!actual.equals(expectedDigest)) {
            throw new InputFileException(file, "is not the dataset " + EvolutionRun.CHECKPOINT + " was computed with"
                    + " (its SHA-256 differs); was it edited? Delete it to have it generated again from config.json");
        }
        Dataset d = DatasetCsv.read(file);
        for (Split s : Split.values()) {
            if (d.split(s).size() != config.dataset().size(s)) {
                throw new InputFileException(file, "has " + d.split(s).size() + " " + s.label() + " patterns but "
                        + EvolutionRun.CONFIG + " asks for " + config.dataset().size(s));
            }
        }
        return new Loaded(d, actual);
    }

    /** The SHA-256 of {@code data}'s file content, without writing it. */
    static String digest(Dataset data) {
        MessageDigest md = Sha256.newDigest();
        try {
            Writer w = new BufferedWriter(new OutputStreamWriter(
                    new DigestOutputStream(OutputStream.nullOutputStream(), md), StandardCharsets.UTF_8), 1 << 16);
            DatasetCsv.write(data, w);
            w.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return Sha256.hex(md.digest());
    }

    static String digest(Path file) {
        MessageDigest md = Sha256.newDigest();
        try (InputStream in = Files.newInputStream(file)) {
            byte[] buf = new byte[1 << 16];
            for (int n; (n = in.read(buf)) > 0; ) {
                md.update(buf, 0, n);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
        return Sha256.hex(md.digest());
    }
}
