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

    @Test
    void aSymbolicLinkIsWrittenThroughAndStays() throws Exception {
        Path real = dir.resolve("sub").resolve("real.txt");
        AtomicFiles.writeString(real, "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.txt"), Path.of("sub", "real.txt"));

        AtomicFiles.writeString(link, "new");

        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.readString(real)).isEqualTo("new");
        assertThat(Files.list(real.getParent())).containsExactly(real);
    }

    @Test
    void aDanglingLinkIsRefusedWithTheReason() throws Exception {
        Path link = Files.createSymbolicLink(dir.resolve("out.csv"), Path.of("nowhere", "x.csv"));

        assertThatThrownBy(() -> AtomicFiles.writeString(link, "x")).isInstanceOf(OutputPathException.class)
                .hasMessage(link + ": is a symbolic link to nowhere/x.csv, which does not exist; give the file to"
                        + " write, or remove the link");
        assertThat(Files.isSymbolicLink(link)).isTrue();
    }

    @Test
    void aFifoIsRefusedAndStaysAFifo() throws Exception {
        Path fifo = dir.resolve("pipe");
        assumeTrue(new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor() == 0, "mkfifo");

        assertThatThrownBy(() -> AtomicFiles.writeString(fifo, "x")).isInstanceOf(OutputPathException.class)
                .hasMessage(fifo + ": is a FIFO (named pipe), not a regular file; evojoint writes only regular files");

        assertThat(Files.isRegularFile(fifo)).isFalse();
        assertThat(Files.exists(fifo)).isTrue();
        assertThat(listing()).containsExactly(fifo);
    }

    @Test
    void aSocketIsRefused() throws Exception {
        Path sock = dir.resolve("s.sock");
        try (var ch = java.nio.channels.ServerSocketChannel.open(java.net.StandardProtocolFamily.UNIX)) {
            ch.bind(java.net.UnixDomainSocketAddress.of(sock));

            assertThatThrownBy(() -> AtomicFiles.writeString(sock, "x")).isInstanceOf(OutputPathException.class)
                    .hasMessageContaining("is a socket, not a regular file");
            assertThat(Files.isRegularFile(sock)).isFalse();
        }
    }

    /** Checked only: a test that wrote to a device node as root would replace it if the check were broken. */
    @Test
    void aDeviceIsRefused() {
        Path dev = Path.of("/dev/null");
        assumeTrue(Files.exists(dev), "/dev/null");

        assertThatThrownBy(() -> AtomicFiles.checkWritable(dev)).isInstanceOf(OutputPathException.class)
                .hasMessage("/dev/null: is a character device, not a regular file; evojoint writes only regular files");
    }

    @Test
    void aDirectoryOrAPathBelowAFileIsRefused() throws Exception {
        Path file = Files.writeString(dir.resolve("f"), "x");

        assertThatThrownBy(() -> AtomicFiles.writeString(dir, "x")).isInstanceOf(OutputPathException.class)
                .hasMessage(dir + ": is a directory; give a file name");
        assertThatThrownBy(() -> AtomicFiles.writeString(file.resolve("sub").resolve("g"), "x"))
                .isInstanceOf(OutputPathException.class)
                .hasMessage(file.resolve("sub").resolve("g") + ": cannot be created: " + file
                        + " is a file, not a directory");
    }

    /** NAME_MAX is 255 bytes; the temporary name of any legal name must fit it (a 244-byte name was refused). */
    @Test
    void namesUpToTheLimitAreWritten() throws Exception {
        for (String name : new String[] {"a".repeat(244), "b".repeat(255), "\u00e9".repeat(127) + "c"}) {
            assertThat(name.getBytes(java.nio.charset.StandardCharsets.UTF_8).length).isLessThanOrEqualTo(255);
            Path f = dir.resolve(name);

            AtomicFiles.writeString(f, "x");

            assertThat(Files.readString(f)).isEqualTo("x");
        }
        assertThat(AtomicFiles.temporaryName("\u00e9".repeat(200), -1L).getBytes(java.nio.charset.StandardCharsets.UTF_8))
                .hasSizeLessThanOrEqualTo(255);
        assertThat(AtomicFiles.temporaryName("out.csv", 35)).isEqualTo(".out.csv.z.tmp");
        assertThat(AtomicFiles.inProgress()).isEmpty();
    }
}
