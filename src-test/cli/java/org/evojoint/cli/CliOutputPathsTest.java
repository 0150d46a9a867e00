package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Output paths that cannot be written as files (issue 6, faults 2 and 9): one line that says what is wrong, exit
 * code 4 for every kind (a file where a directory is needed, or below a file, a special file, a dangling link),
 * and nothing at the path replaced, even with {@code --force}.
 */
class CliOutputPathsTest {

    @TempDir
    Path dir;

    private static final Path CONFIG = CliRun.sample(CliRun.REGULAR);

    @Test
    void aFifoIsRefusedAndKeptEvenWithForce() throws Exception {
        Path fifo = dir.resolve("pipe.csv");
        assumeTrue(new ProcessBuilder("mkfifo", fifo.toString()).start().waitFor() == 0, "mkfifo");

        CliRun r = CliRun.of("dataset", CONFIG, "--out", fifo, "--force");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(r.err()).isEqualTo("evojoint: " + fifo + ": is a FIFO (named pipe), not a regular file; evojoint"
                + " writes only regular files\n");
        assertThat(Files.exists(fifo) && !Files.isRegularFile(fifo)).isTrue();
    }

    @Test
    void aDanglingLinkGivesItsReason() throws Exception {
        Path link = Files.createSymbolicLink(dir.resolve("out.csv"), dir.resolve("missing").resolve("x.csv"));

        CliRun r = CliRun.of("dataset", CONFIG, "--out", link);

        assertThat(r.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(r.err()).isEqualTo("evojoint: " + link + ": is a symbolic link to " + dir.resolve("missing")
                .resolve("x.csv") + ", which does not exist; give the file to write, or remove the link\n");
        assertThat(Files.isSymbolicLink(link)).isTrue();
    }

    @Test
    void aLinkToAFileIsWrittenThroughWithForce() throws Exception {
        Path target = Files.writeString(dir.resolve("real.csv"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("link.csv"), target);

        assertThat(CliRun.of("dataset", CONFIG, "--out", link).exitCode()).isEqualTo(ExitCodes.OUTPUT_EXISTS);
        CliRun r = CliRun.of("dataset", CONFIG, "--out", link, "--force");

        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.readString(target)).startsWith("split,in_w");
    }

    @Test
    void aFileWhereADirectoryIsNeededAndAPathBelowAFileExitAlike() throws Exception {
        Path file = Files.writeString(dir.resolve("file"), "x");

        CliRun runInFile = CliRun.of("evolve", CONFIG, "--out", file, "--quiet");
        CliRun runBelowFile = CliRun.of("evolve", CONFIG, "--out", file.resolve("sub"), "--quiet");
        CliRun dataBelowFile = CliRun.of("dataset", CONFIG, "--out", file.resolve("sub"));
        CliRun dataInDirectory = CliRun.of("dataset", CONFIG, "--out", dir);

        assertThat(runInFile.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(runInFile.err()).isEqualTo("evojoint: " + file
                + ": exists and is not a directory; give a directory for the run\n");
        assertThat(runBelowFile.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(runBelowFile.err()).isEqualTo("evojoint: " + file.resolve("sub") + ": cannot be created: " + file
                + " is a file, not a directory\n");
        assertThat(dataBelowFile.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(dataBelowFile.err()).isEqualTo(runBelowFile.err());
        assertThat(dataInDirectory.exitCode()).isEqualTo(ExitCodes.IO_ERROR);
        assertThat(Files.readString(file)).isEqualTo("x");
    }

    /** A 244-byte name was refused because the temporary name was 19 bytes longer than NAME_MAX. */
    @Test
    void aLongLegalNameIsWritten() throws Exception {
        for (int length : new int[] {244, 255}) {
            Path out = dir.resolve("d".repeat(length - 4) + ".csv");

            CliRun r = CliRun.of("dataset", CONFIG, "--out", out);

            assertThat(r.exitCode()).as(r.err()).isZero();
            assertThat(Files.readString(out)).startsWith("split,in_w");
        }
    }
}
