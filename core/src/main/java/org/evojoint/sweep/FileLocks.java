package org.evojoint.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

/**
 * Exclusive file locks on the lock files of a sweep directory ({@code local/}), released by the operating
 * system when the process ends however it ends, so a killed sweep leaves no stale lock.
 */
final class FileLocks {

    private FileLocks() {
    }

    /** A held lock; closing releases it. */
    static final class Held implements AutoCloseable {
        private final FileChannel channel;

        private Held(FileChannel channel) {
            this.channel = channel;
        }

        @Override
        public void close() {
            try {
                channel.close(); // releases the lock
            } catch (IOException ignored) {
                // the lock goes with the process anyway
            }
        }
    }

    /** The lock of {@code file}, or null when another holder (process, or this JVM) has it. */
    static Held tryLock(Path file) {
        FileChannel ch = open(file);
        try {
            FileLock l = ch.tryLock();
            if (l != null) {
                return new Held(ch);
            }
        } catch (OverlappingFileLockException e) {
            // held in this JVM
        } catch (IOException e) {
            close(ch);
            throw new UncheckedIOException("cannot lock " + file + ": " + e.getMessage(), e);
        }
        close(ch);
        return null;
    }

    /** The lock of {@code file}, waiting for it (the holders keep it for milliseconds). */
    static Held lock(Path file) {
        for (int attempt = 0; ; attempt++) {
            FileChannel ch = open(file);
            try {
                ch.lock();
                return new Held(ch);
            } catch (OverlappingFileLockException e) {
                close(ch); // another thread of this JVM holds it: wait and try again
                try {
                    Thread.sleep(Math.min(50, 1 + attempt));
                } catch (InterruptedException ie) {
                    Thread.currentThread().interrupt();
                    throw new IllegalStateException("interrupted while waiting for " + file, ie);
                }
            } catch (IOException e) {
                close(ch);
                throw new UncheckedIOException("cannot lock " + file + ": " + e.getMessage(), e);
            }
        }
    }

    private static FileChannel open(Path file) {
        try {
            Files.createDirectories(file.getParent());
            return FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot lock " + file + ": " + e.getMessage(), e);
        }
    }

    private static void close(FileChannel ch) {
        try {
            ch.close();
        } catch (IOException ignored) {
            // nothing was locked
        }
    }
}
