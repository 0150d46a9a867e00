package org.evojoint.experiment;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * The write lock of a run directory: an exclusive {@link FileChannel#tryLock() file lock} on {@code run.lock}
 * inside it, held while a run writes there, so that two evolutions (two processes, or two runs in one JVM) never
 * write into one directory. The operating system releases the lock when the process ends, however it ends, so a
 * killed run leaves no stale lock; the file itself stays (empty after an orderly close; a killed owner's process id
 * otherwise) and is harmless.
 * Readers ({@link RunView}) take no lock.
 */
final class RunLock implements AutoCloseable {

    static final String FILE = "run.lock";

    private final FileChannel channel;
    private final FileLock lock;

    private RunLock(FileChannel channel, FileLock lock) {
        this.channel = channel;
        this.lock = lock;
    }

    /** Takes the lock of {@code dir} (which must exist), or throws {@link RunDirectory.LockedException}. */
    static RunLock acquire(Path dir) {
        Path file = dir.resolve(FILE);
        FileChannel ch;
        try {
            ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ, StandardOpenOption.WRITE);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot lock " + dir + ": " + e.getMessage(), e);
        }
        try {
            FileLock l;
            try {
                l = ch.tryLock();
            } catch (OverlappingFileLockException e) {
                throw new RunDirectory.LockedException(dir + " is in use by another run in this process");
            }
            if (l == null) {
                throw new RunDirectory.LockedException(dir + " is in use by another evojoint process" + owner(ch)
                        + "; wait for it to finish (or stop it) before writing there");
            }
            ch.truncate(0);
            ch.write(ByteBuffer.wrap((ProcessHandle.current().pid() + "\n").getBytes(StandardCharsets.US_ASCII)), 0);
            return new RunLock(ch, l);
        } catch (IOException | RuntimeException e) {
            closeQuietly(ch);
            if (e instanceof IOException) {
                throw new UncheckedIOException("cannot lock " + dir + ": " + e.getMessage(), (IOException) e);
            }
            throw (RuntimeException) e;
        }
    }

    private static String owner(FileChannel ch) {
        try {
            ByteBuffer b = ByteBuffer.allocate(32);
            ch.read(b, 0);
            String pid = new String(b.array(), 0, b.position(), StandardCharsets.US_ASCII).trim();
            return pid.matches("[0-9]{1,19}") ? " (process " + pid + ")" : "";
        } catch (IOException e) {
            return "";
        }
    }

    private static void closeQuietly(FileChannel ch) {
        try {
            ch.close();
        } catch (IOException ignored) {
            // nothing was locked
        }
    }

    /**
     * Empties the file (its process id is stale from now on, and a finished run's directory then does not depend
     * on which process wrote it), then releases the lock.
     */
    @Override
    public void close() {
        try {
            channel.truncate(0);
        } catch (IOException ignored) {
            // a stale process id in the file is harmless
        }
        try {
            lock.release();
        } catch (IOException ignored) {
            // closing the channel releases it too
        }
        closeQuietly(channel);
    }
}
