package org.evojoint.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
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

    /** Thrown when another run holds the write lock of a run directory. */
    public static final class LockedException extends IllegalStateException {
        private static final long serialVersionUID = 1L;

        LockedException(String message) {
            super(message);
        }
    }

    /**
     * Removes the temporary files that an atomic write of one of {@code names} leaves in {@code dir} when the
     * process is killed between creating and renaming it ({@code .NAME.RANDOM.tmp}, see {@code io.AtomicFiles}),
     * and nothing else. Only safe while holding the directory's lock: another writer's temporary files are
     * in use. Returns the files removed.
     */
    static List<Path> removeTemporaryFiles(Path dir, List<String> names) {
        List<Path> removed = new ArrayList<>();
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : (Iterable<Path>) s.sorted()::iterator) {
                String f = p.getFileName().toString();
                for (String n : names) {
                    if (AtomicFiles.isTemporaryFor(f, n) && Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) {
                        Files.delete(p);
                        removed.add(p);
                        break;
                    }
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot clean " + dir + ": " + e.getMessage(), e);
        }
        return removed;
    }

    /**
     * Makes {@code dir} ready: refuses a non-empty one unless {@code force}, in which case the files named in
     * {@code replaced} are removed (other files are left alone); creates it if needed.
     */
    public static void prepare(Path dir, boolean force, List<String> replaced, String advice) {
        prepare(dir, force, replaced, advice, List.of());
    }

    /** Like {@link #prepare(Path, boolean, List, String)}, with files named in {@code ignored} not counted. */
    static void prepare(Path dir, boolean force, List<String> replaced, String advice, List<String> ignored) {
        try {
            if (Files.exists(dir) && !Files.isDirectory(dir)) {
                throw new OutputPathException(dir, "exists and is not a directory; give a directory for the run");
            }
            if (Files.isDirectory(dir)) {
                boolean empty;
                try (Stream<Path> s = Files.list(dir)) {
                    empty = s.noneMatch(p -> !ignored.contains(p.getFileName().toString()));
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
