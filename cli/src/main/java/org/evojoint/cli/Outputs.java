package org.evojoint.cli;

import java.nio.file.Files;
import java.nio.file.Path;

import org.evojoint.io.AtomicFiles;

/**
 * The overwrite policy shared by all commands: an existing output is replaced only with {@code --force}. What
 * the path may be is {@link AtomicFiles#checkWritable}'s rule (a regular file, nothing, or a link to a file; a
 * directory, special file or dangling link is refused as a file-system error, exit code 4), checked before the
 * command's work starts.
 */
final class Outputs {

    private Outputs() {
    }

    static void checkFile(Path out, boolean force) {
        Path file = AtomicFiles.checkWritable(out);
        if (Files.exists(file) && !force) {
            throw CliException.outputExists(out);
        }
    }
}
