package org.evojoint.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.OutputPathException;

/**
 * Combines the directories of a sweep's shards into one sweep directory, the same byte for byte (outside
 * {@code local/}) as the directory an unsharded run of the sweep writes: {@code sweep.json}, every complete
 * cell's run directory copied from the shard that completed it, the cells' timings, and the index written
 * afresh. Refuses shards of different sweeps, a cell complete in more than one shard, and cells complete in
 * none, naming them.
 */
public final class SweepMerge {

    private static final int NAMED = 10;

    private SweepMerge() {
    }

    /** Merges {@code shards} into {@code out}, which must be absent or empty; returns the sweep. */
    public static Sweep merge(List<Path> shards, Path out) {
        if (shards.isEmpty()) {
            throw new SweepException("merge needs at least one shard directory");
        }
        String text = null;
        Path first = null;
        for (Path s : shards) {
            Path f = s.resolve(SweepRun.SWEEP_FILE);
            if (!Files.isRegularFile(f)) {
                throw new InputFileException(s, "is not a sweep directory (it has no " + SweepRun.SWEEP_FILE + ")");
            }
            String t = SweepRun.read(f);
            if (text == null) {
                text = t;
                first = s;
            } else if (!text.equals(t)) {
                throw new SweepException(s + " holds a different sweep than " + first + " (their "
                        + SweepRun.SWEEP_FILE + " differ)");
            }
        }
        Sweep sweep = Sweep.of(SweepReader.parse(text, first.toAbsolutePath()));
        List<Path> from = new ArrayList<>();
        List<String> missing = new ArrayList<>(), overlapping = new ArrayList<>();
        for (SweepCell c : sweep.cells()) {
            List<Path> have = new ArrayList<>();
            for (Path s : shards) {
                if (SweepIndex.isComplete(s.resolve(c.dir()), c)) {
                    have.add(s);
                }
            }
            if (have.isEmpty()) {
                missing.add(c.id());
            } else if (have.size() > 1) {
                overlapping.add(c.id() + " (in " + have.get(0) + " and " + have.get(1) + ")");
            }
            from.add(have.isEmpty() ? null : have.get(0));
        }
        if (!overlapping.isEmpty()) {
            throw new SweepException(overlapping.size() + " cell(s) are complete in more than one shard: "
                    + names(overlapping));
        }
        if (!missing.isEmpty()) {
            throw new SweepException(missing.size() + " of " + sweep.cells().size() + " cell(s) are complete in no"
                    + " shard: " + names(missing));
        }
        prepare(out);
        AtomicFiles.writeString(out.resolve(SweepRun.SWEEP_FILE), text);
        for (SweepCell c : sweep.cells()) {
            Path shard = from.get(c.index());
            copyFiles(shard.resolve(c.dir()), out.resolve(c.dir()));
            Path timing = shard.resolve(SweepRun.TIMINGS).resolve(c.id() + ".json");
            if (Files.isRegularFile(timing)) {
                copy(timing, out.resolve(SweepRun.TIMINGS).resolve(c.id() + ".json"));
            }
        }
        SweepIndex.write(sweep, out);
        return sweep;
    }

    private static String names(List<String> ids) {
        String s = String.join(", ", ids.subList(0, Math.min(NAMED, ids.size())));
        return ids.size() > NAMED ? s + ", ... (" + (ids.size() - NAMED) + " more)" : s;
    }

    private static void prepare(Path out) {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new OutputPathException(out, "exists and is not a directory; give a directory for the merge");
        }
        if (Files.isDirectory(out)) {
            try (Stream<Path> s = Files.list(out)) {
                if (s.findAny().isPresent()) {
                    throw new SweepRun.OccupiedException(out + " is not empty; give a new or empty directory");
                }
            } catch (IOException e) {
                throw new UncheckedIOException("cannot read " + out + ": " + e.getMessage(), e);
            }
        }
        AtomicFiles.checkCreatable(out, out);
    }

    /** The regular files of a run directory (not its temporary files), in name order. */
    private static void copyFiles(Path from, Path to) {
        try (Stream<Path> s = Files.list(from)) {
            for (Path p : (Iterable<Path>) s.sorted()::iterator) {
                String name = p.getFileName().toString();
                if (Files.isRegularFile(p) && !(name.startsWith(".") && name.endsWith(".tmp"))) {
                    copy(p, to.resolve(name));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + from + ": " + e.getMessage(), e);
        }
    }

    private static void copy(Path from, Path to) {
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(from);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + from + ": " + e.getMessage(), e);
        }
        AtomicFiles.write(to, o -> o.write(bytes));
    }
}
