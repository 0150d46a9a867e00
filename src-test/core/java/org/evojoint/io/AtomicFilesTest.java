package org.evojoint.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Atomic writes: all or nothing, no leftovers, and the file looks like any other new file. */
class AtomicFilesTest {

    @TempDir
    Path dir;

    private Stream<Path> listing() throws IOException {
        return Files.list(dir);
    }

    @Test
    void writesAndReplacesWithoutLeavingTemporaryFiles() throws Exception {
        Path f = dir.resolve("a.txt");

        AtomicFiles.writeString(f, "one");
        AtomicFiles.writeText(f, w -> w.write("two"));

        assertThat(Files.readString(f)).isEqualTo("two");
        assertThat(listing()).containsExactly(f);
    }

    @Test
    void failedWriteKeepsTheOldFileAndRemovesTheTemporaryOne() throws Exception {
        Path f = dir.resolve("a.txt");
        AtomicFiles.writeString(f, "old");

        assertThatThrownBy(() -> AtomicFiles.write(f, out -> {
            out.write("half".getBytes());
            throw new IOException("disk full");
        })).isInstanceOf(UncheckedIOException.class).hasMessageContaining("a.txt").hasMessageContaining("disk full");

        assertThat(Files.readString(f)).isEqualTo("old");
        assertThat(listing()).containsExactly(f);
    }

    @Test
    void createsMissingParentDirectories() throws Exception {
        Path f = dir.resolve("x").resolve("y").resolve("a.txt");

        AtomicFiles.writeString(f, "deep");

        assertThat(Files.readString(f)).isEqualTo("deep");
    }

    /** A temporary file from {@code Files.createTempFile} is owner-only; the result must not inherit that. */
    @Test
    void newFileGetsTheSamePermissionsAsAPlainlyCreatedFile() throws Exception {
        assumeTrue(Files.getFileAttributeView(dir, PosixFileAttributeView.class) != null, "POSIX file system");
        Path plain = Files.createFile(dir.resolve("plain.txt"));
        Path f = dir.resolve("atomic.txt");

        AtomicFiles.writeString(f, "x");

        assertThat(Files.getPosixFilePermissions(f)).isEqualTo(Files.getPosixFilePermissions(plain));
    }
}
