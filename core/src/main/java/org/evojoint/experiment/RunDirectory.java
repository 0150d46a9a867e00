package org.evojoint.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.evojoint.io.AtomicFiles;
import org.evojoint.io.OutputPathException;

/** The overwrite policy of output directories: a non-empty directory is used only when the caller forces it. */
public final class RunDirectory {

    private RunDirectory() {
    }

    /** Thrown when a directory with content would be written into without {@code force}. */
    public static final class NotEmptyException extends IllegalStateException {
        private static final long serialVersionUID = 1L;

        NotEmptyException(String message) {
            super(message);
        }
    }

    /**
     * Makes {@code dir} ready: refuses a non-empty one unless {@code force}, in which case the files named in
     * {@code replaced} are removed (other files are left alone); creates it if needed.
     */
    public static void prepare(Path dir, boolean force, List<String> replaced, String advice) {
        try {
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new OutputPathException(dir, "exists and is not a directory; give a directory for the run");
            }
            if (Files.isDirectory(dir)) {
                boolean empty;
                try (Stream<Path> s = Files.list(dir)) {
                    empty = s.findAny().isEmpty();
                }
                if (!empty && !force) {
                    throw new NotEmptyException(dir + " is not empty; " + advice);
                }
                for (String f : replaced) {
                    Files.deleteIfExists(dir.resolve(f));
                }
            }
            AtomicFiles.checkCreatable(dir, dir);
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot prepare " + dir + ": " + e.getMessage(), e);
        }
    }
}
