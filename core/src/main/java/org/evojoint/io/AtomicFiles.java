package org.evojoint.io;

import java.io.BufferedOutputStream;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ThreadLocalRandom;
import java.util.regex.Pattern;

/**
 * Writes files atomically: the content goes to a temporary file in the same directory, is flushed to disk,
 * and is then renamed over the target. A reader (or a crash) sees the old file or the new one, never half of
 * one. Whether an existing target may be replaced is the caller's decision.
 *
 * <p>What the target may be ({@link #checkWritable}): a regular file or nothing. A symbolic link is written
 * through: its final target is replaced and the link stays, so that a link into another directory keeps
 * pointing where it did; a link to nothing is refused, since it is unclear whether the user meant the link or
 * where it points. A directory or a special file (FIFO, device, socket) is refused: renaming over it would
 * replace the device node itself rather than write to it.
 *
 * <p>Temporary names are {@code .NAME.RANDOM.tmp}, with {@code NAME} shortened when needed so that they fit the
 * file-name limit of {@value #NAME_MAX} bytes whenever the target's name does.
 *
 * <p>When the JVM shuts down during a write (Ctrl-C, a SIGTERM), a shutdown hook removes every temporary file
 * still in progress and says so on stderr, so that an interrupted command leaves no partial output behind.
 */
public final class AtomicFiles {

    /** The longest file name, in bytes, that Linux and macOS file systems take. */
    public static final int NAME_MAX = 255;
    /** {@code "."} before the name, then {@code "."}, at most 13 base-36 digits and {@code ".tmp"} after it. */
    private static final int TEMPORARY_OVERHEAD = 1 + 1 + 13 + 4;

    private static final Set<Path> IN_PROGRESS = ConcurrentHashMap.newKeySet();
    private static final Object HOOK_LOCK = new Object();
    private static boolean hookInstalled;

    private AtomicFiles() {
    }

    /** Something that writes content to a stream. */
    @FunctionalInterface
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Something that writes text. */
    @FunctionalInterface
    public interface TextContent {
        void writeTo(Writer out) throws IOException;
    }

    public static void writeString(Path target, String text) {
        write(target, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }

    public static void writeText(Path target, TextContent content) {
        write(target, out -> {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8), 1 << 16);
            content.writeTo(w);
            w.flush();
        });
    }

    /**
     * The file that writing {@code target} replaces: {@code target} itself, or the final target of a symbolic
     * link, as an absolute path. Commands call it before long work so that a bad output path fails at once.
     *
     * @throws OutputPathException when {@code target} is a directory, a special file, a symbolic link to nothing,
     *                             or a path below a file
     */
    public static Path checkWritable(Path target) {
        Path abs = target.toAbsolutePath();
        Path file = abs;
        if (Files.isSymbolicLink(abs)) {
            try {
                file = abs.toRealPath();
            } catch (IOException e) {
                throw new OutputPathException(target, "is a symbolic link to " + linkTarget(abs)
                        + (e instanceof NoSuchFileException ? ", which does not exist" : ", which cannot be resolved: "
                        + e.getMessage()) + "; give the file to write, or remove the link");
            }
        }
        BasicFileAttributes a = attributes(file);
        if (a != null) {
            if (a.isDirectory()) {
                throw new OutputPathException(target, "is a directory; give a file name");
            }
            if (!a.isRegularFile()) {
                throw new OutputPathException(target, "is " + specialKind(file)
                        + ", not a regular file; evojoint writes only regular files");
            }
        }
        checkCreatable(target, file);
        return file;
    }

    /**
     * Whether {@code path} (for the message: {@code given}) can be created: its nearest existing ancestor is a
     * directory (or a link to one).
     *
     * @throws OutputPathException when that ancestor is a file
     */
    public static void checkCreatable(Path given, Path path) {
        for (Path p = path.toAbsolutePath().getParent(); p != null; p = p.getParent()) {
            if (attributes(p) == null) {
                continue; // missing: created by the write
            }
            if (!Files.isDirectory(p)) { // follows a link to a directory
                throw new OutputPathException(given, "cannot be created: " + p + " is a file, not a directory");
            }
            return;
        }
    }

    private static BasicFileAttributes attributes(Path p) {
        try {
            return Files.readAttributes(p, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
        } catch (IOException e) {
            return null;
        }
    }

    private static String linkTarget(Path link) {
        try {
            return Files.readSymbolicLink(link).toString();
        } catch (IOException e) {
            return "an unreadable target";
        }
    }

    /** "a FIFO", "a device", "a socket" as far as the platform says, else "a special file". */
    private static String specialKind(Path p) {
        try {
            int mode = (Integer) Files.getAttribute(p, "unix:mode", LinkOption.NOFOLLOW_LINKS);
            switch (mode & 0170000) {
                case 0010000: return "a FIFO (named pipe)";
                case 0020000: return "a character device";
                case 0060000: return "a block device";
                case 0140000: return "a socket";
                default: return "a special file";
            }
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException | ClassCastException e) {
            return "a special file";
        }
    }

    /**
     * The temporary name for a target named {@code name}: {@code .NAME.RANDOM.tmp}, with {@code NAME} cut (at a
     * character boundary) so that the whole fits {@link #NAME_MAX} bytes in UTF-8.
     */
    static String temporaryName(String name, long random) {
        int budget = NAME_MAX - TEMPORARY_OVERHEAD;
        StringBuilder kept = new StringBuilder(name.length());
        int bytes = 0;
        for (int i = 0; i < name.length(); ) {
            int cp = name.codePointAt(i);
            int len = new String(Character.toChars(cp)).getBytes(StandardCharsets.UTF_8).length;
            if (bytes + len > budget) {
                break;
            }
            kept.appendCodePoint(cp);
            bytes += len;
            i += Character.charCount(cp);
        }
        return "." + kept + "." + Long.toUnsignedString(random, 36) + ".tmp";
    }

    /**
     * Whether {@code fileName} is a temporary file that writing a target named {@code name} leaves behind when the
     * writer dies before renaming it (a kill -9): {@code .NAME.RANDOM.tmp} as {@link #temporaryName} makes it.
     */
    public static boolean isTemporaryFor(String fileName, String name) {
        String prefix = temporaryName(name, 0);
        prefix = prefix.substring(0, prefix.length() - "0.tmp".length());
        return fileName.startsWith(prefix) && fileName.endsWith(".tmp")
                && TEMPORARY_SUFFIX.matcher(fileName.substring(prefix.length())).matches();
    }

    /** What follows {@code .NAME.} in a temporary name: an unsigned long in base 36, then {@code .tmp}. */
    private static final Pattern TEMPORARY_SUFFIX = Pattern.compile("[0-9a-z]{1,13}\\.tmp");

    /**
     * A new empty file in {@code dir} with the default permissions of new files. Not
     * {@code Files.createTempFile}: its files are owner-only, and the rename would hand that on to the target.
     * It is registered for removal on shutdown before this returns.
     */
    private static Path newTemporaryFile(Path dir, String name) throws IOException {
        installHook();
        for (int attempt = 1; ; attempt++) {
            Path p = dir.resolve(temporaryName(name, ThreadLocalRandom.current().nextLong()));
            IN_PROGRESS.add(p); // before it exists: a shutdown right after creation still removes it
            try {
                return Files.createFile(p); // fails rather than reuses when the name exists
            } catch (FileAlreadyExistsException e) {
                IN_PROGRESS.remove(p);
                if (attempt == 100) {
                    throw e;
                }
            } catch (IOException | RuntimeException e) {
                IN_PROGRESS.remove(p);
                throw e;
            }
        }
    }

    public static void write(Path target, Content content) {
        Path file = checkWritable(target);
        Path dir = file.getParent();
        Path tmp = null;
        try {
            Files.createDirectories(dir);
            tmp = newTemporaryFile(dir, file.getFileName().toString());
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE);
                 OutputStream out = new BufferedOutputStream(Channels.newOutputStream(ch), 1 << 16)) {
                content.writeTo(out);
                out.flush();
                ch.force(true); // on disk before the rename makes it visible
            }
            checkWritable(target); // a FIFO or directory put there meanwhile is still not replaced
            try {
                Files.move(tmp, file, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING);
            }
            IN_PROGRESS.remove(tmp);
            tmp = null;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + target + ": " + e.getMessage(), e);
        } finally {
            if (tmp != null) {
                try {
                    Files.deleteIfExists(tmp);
                } catch (IOException ignored) {
                    // the original failure matters more than a leftover temporary file
                } finally {
                    IN_PROGRESS.remove(tmp);
                }
            }
        }
    }

    /** The temporary files being written now (for tests). */
    static Set<Path> inProgress() {
        return Set.copyOf(IN_PROGRESS);
    }

    private static void installHook() {
        synchronized (HOOK_LOCK) {
            if (!hookInstalled) {
                Runtime.getRuntime().addShutdownHook(new Thread(AtomicFiles::removeInProgress,
                        "evojoint-remove-temporary-files"));
                hookInstalled = true;
            }
        }
    }

    /** On shutdown: an output still being written is incomplete; remove it and say so. */
    private static void removeInProgress() {
        PrintStream err = System.err;
        for (Path p : Set.copyOf(IN_PROGRESS)) {
            try {
                if (Files.deleteIfExists(p)) {
                    err.println("evojoint: stopped before an output was complete; removed the partial file " + p);
                }
            } catch (IOException e) {
                err.println("evojoint: stopped before an output was complete; could not remove the partial file " + p
                        + ": " + e.getMessage());
            }
        }
        err.flush();
    }
}
