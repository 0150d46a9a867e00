package org.evojoint.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CancellationException;
import java.util.stream.Stream;

import org.evojoint.config.ConfigWriter;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.OutputPathException;

/**
 * Runs a sweep, or one shard of it, in a sweep directory:
 * <ul>
 *   <li>{@code sweep.json}: the resolved sweep ({@link Sweep#json()});</li>
 *   <li>{@code cells.csv}, {@code cells.json}: the index ({@link SweepIndex}), rewritten after every cell;</li>
 *   <li>{@code cells/<id>/}: one normal run directory per cell ({@link EvolutionRun}), written without wall times
 *       so that it is the same byte for byte whoever runs it, with however many threads;</li>
 *   <li>{@code local/}: what belongs to the sessions that ran the sweep and not to its results: the shard
 *       locks, the index lock, and {@code timings/<id>.json} (the wall time and threads of the session that
 *       completed each cell). It is outside the byte-for-byte guarantee.</li>
 * </ul>
 * Running again resumes: complete cells ({@link SweepIndex#isComplete}) are skipped, started ones continue from
 * their checkpoints, missing ones start. Each shard holds the lock {@code local/shard-I-of-N.lock}, so a second
 * sweep of the same shard in the directory is refused while shards of one sweep run side by side; each cell's
 * run directory has its own lock as every run does.
 */
public final class SweepRun {

    public static final String SWEEP_FILE = "sweep.json";
    public static final String LOCAL = "local";
    public static final String TIMINGS = LOCAL + "/timings";
    static final String INDEX_LOCK = LOCAL + "/index.lock";

    private SweepRun() {
    }

    /** Thrown when the directory holds another sweep or other files, and {@code force} was not given. */
    public static final class OccupiedException extends IllegalStateException {
        private static final long serialVersionUID = 1L;

        OccupiedException(String message) {
            super(message);
        }
    }

    /** Thrown when another process (or thread) runs the same shard in the directory. */
    public static final class InUseException extends IllegalStateException {
        private static final long serialVersionUID = 1L;

        InUseException(String message) {
            super(message);
        }
    }

    /**
     * What a session did: of the shard's {@code cells}, {@code skipped} were complete before, {@code completed}
     * were completed now; {@code stopped} when {@link RunControl#stop()} ended it early.
     */
    public record Outcome(int cells, int skipped, int completed, boolean stopped) {
    }

    /**
     * Runs {@code shard} of {@code sweep} in {@code dir} with {@code threads} worker threads. With {@code force},
     * a directory holding another sweep (or other files) is used, and every cell of the shard starts anew.
     *
     * @throws InterruptedException when the thread is interrupted (as by Ctrl-C); running again resumes
     */
    public static Outcome run(Sweep sweep, Path dir, Shard shard, int threads, boolean force, SweepListener listener,
                              RunControl control) throws InterruptedException {
        return run(sweep, dir, shard, threads, force, false, listener, control);
    }

    /**
     * As {@link #run(Sweep, Path, Shard, int, boolean, SweepListener, RunControl)}; with {@code breadthFirst} the
     * shard's cells run repeat by repeat (repeat 1 of every combination, then repeat 2, ...) instead of in index
     * order, so that a study stopped early holds the same number of repeats of every combination. The order
     * changes when a cell runs, never what it computes.
     */
    public static Outcome run(Sweep sweep, Path dir, Shard shard, int threads, boolean force, boolean breadthFirst,
                              SweepListener listener, RunControl control) throws InterruptedException {
        if (Files.exists(dir) && !Files.isDirectory(dir)) {
            throw new OutputPathException(dir, "exists and is not a directory; give a directory for the sweep");
        }
        AtomicFiles.checkCreatable(dir, dir);
        boolean fresh = checkContent(sweep, dir, force);
        Path lockFile = dir.resolve(LOCAL).resolve("shard-" + shard.index() + "-of-" + shard.count() + ".lock");
        try (FileLocks.Held lock = FileLocks.tryLock(lockFile)) {
            if (lock == null) {
                throw new InUseException(dir + " is in use by another sweep of shard " + shard + "; wait for it to"
                        + " finish (or stop it) before running that shard there");
            }
            if (fresh || force) {
                try (FileLocks.Held l = FileLocks.lock(dir.resolve(INDEX_LOCK))) {
                    removeTemporaryFiles(dir);
                    AtomicFiles.writeString(dir.resolve(SWEEP_FILE), sweep.json());
                }
            }
            return runCells(sweep, dir, shard, threads, force, breadthFirst, listener, control);
        }
    }

    private static Outcome runCells(Sweep sweep, Path dir, Shard shard, int threads, boolean force,
                                    boolean breadthFirst, SweepListener listener, RunControl control)
            throws InterruptedException {
        java.util.Comparator<SweepCell> order = breadthFirst
                ? java.util.Comparator.comparingInt(SweepCell::repeat).thenComparingInt(SweepCell::index)
                : java.util.Comparator.comparingInt(SweepCell::index);
        List<SweepCell> mine = sweep.cells().stream().filter(c -> shard.contains(c.index())).sorted(order).toList();
        int done = 0;
        long generations = 0, doneGenerations = 0;
        for (SweepCell c : mine) {
            generations += c.config().evolution().generations();
            if (!force && SweepIndex.status(dir, c) == SweepIndex.Status.COMPLETE) {
                done++;
                doneGenerations += c.config().evolution().generations();
            }
        }
        listener.started(mine.size(), done, generations, doneGenerations);
        writeIndex(sweep, dir);
        int completed = 0;
        for (SweepCell c : mine) {
            SweepIndex.Status st = SweepIndex.status(dir, c);
            if (!force && st == SweepIndex.Status.COMPLETE) {
                continue;
            }
            long t0 = System.nanoTime();
            try (EvolutionRun run = open(dir, c, force || st == SweepIndex.Status.PENDING)) {
                EvolutionState cp = run.checkpoint();
                listener.cellStarted(c, cp == null ? 0 : cp.generation() + 1);
                EvolutionResult r;
                try {
                    r = run.run(threads, listener, control, false);
                } catch (CancellationException stoppedBeforeFirstGeneration) {
                    r = null;
                }
                if (r == null || !r.completed()) {
                    writeIndex(sweep, dir);
                    return new Outcome(mine.size(), done, completed, true);
                }
            }
            writeTiming(dir, c, threads, (System.nanoTime() - t0) / 1e9);
            completed++;
            listener.cellCompleted(c);
            writeIndex(sweep, dir);
        }
        return new Outcome(mine.size(), done, completed, false);
    }

    /** The cell's run, created anew or opened to continue; a run directory of another configuration is refused. */
    private static EvolutionRun open(Path dir, SweepCell c, boolean create) {
        Path run = dir.resolve(c.dir());
        String expected = ConfigWriter.toJsonString(c.config());
        if (create) {
            return EvolutionRun.create(c.config(), run, true);
        }
        String actual = read(run.resolve(EvolutionRun.CONFIG));
        if (!actual.equals(expected)) {
            throw new SweepException(run.resolve(EvolutionRun.CONFIG) + " is not the configuration of cell " + c.id()
                    + " of this sweep (was it edited?); pass --force to start the shard's cells again");
        }
        return EvolutionRun.open(run);
    }

    /**
     * Whether {@code dir} is new to the sweep (no {@code sweep.json}); refuses a directory holding a different
     * sweep, or files that are no sweep's, unless {@code force}.
     */
    private static boolean checkContent(Sweep sweep, Path dir, boolean force) {
        Path file = dir.resolve(SWEEP_FILE);
        if (Files.exists(file)) {
            if (!force && !read(file).equals(sweep.json())) {
                throw new OccupiedException(dir + " holds a different sweep (its " + SWEEP_FILE + " is not this"
                        + " sweep); pass --force to run this one there, or give another --out");
            }
            return false;
        }
        if (!force && Files.isDirectory(dir)) {
            try (Stream<Path> s = Files.list(dir)) {
                if (s.anyMatch(p -> !p.getFileName().toString().equals(LOCAL) && !isOwnTemporary(p))) {
                    // another shard may have started the sweep since the check above: it writes sweep.json
                    // before any other file, so a sweep.json there now means the files seen are that sweep's
                    if (Files.exists(file)) {
                        return checkContent(sweep, dir, force);
                    }
                    throw new OccupiedException(dir + " is not empty and holds no sweep; pass --force to run the"
                            + " sweep there, or give another --out");
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot read " + dir + ": " + e.getMessage(), e);
            }
        }
        return true;
    }

    /** Rewrites the index under the index lock, so that the last writer has seen every shard's last cell. */
    static void writeIndex(Sweep sweep, Path dir) {
        try (FileLocks.Held l = FileLocks.lock(dir.resolve(INDEX_LOCK))) {
            removeTemporaryFiles(dir);
            SweepIndex.write(sweep, dir);
        }
    }

    /**
     * Removes what a process killed while writing {@code sweep.json} or the index left ({@code .NAME.RANDOM.tmp});
     * safe under the index lock, which every writer of those files holds.
     */
    private static void removeTemporaryFiles(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                if (isOwnTemporary(p)) {
                    Files.delete(p);
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot clean " + dir + ": " + e.getMessage(), e);
        }
    }

    private static void writeTiming(Path dir, SweepCell c, int threads, double seconds) {
        AtomicFiles.writeString(dir.resolve(TIMINGS).resolve(c.id() + ".json"), String.format(Locale.ROOT,
                "{\"id\": \"%s\", \"threads\": %d, \"seconds\": %s}%n", c.id(), threads, seconds));
    }

    private static boolean isOwnTemporary(Path p) {
        String f = p.getFileName().toString();
        return Stream.of(SWEEP_FILE, SweepIndex.CSV, SweepIndex.JSON).anyMatch(n -> AtomicFiles.isTemporaryFor(f, n))
                && Files.isRegularFile(p);
    }

    static String read(Path file) {
        try {
            return Files.readString(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + file + ": " + e.getMessage(), e);
        }
    }
}
