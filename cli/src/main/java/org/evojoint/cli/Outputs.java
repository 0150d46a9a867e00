package org.evojoint.cli;

import java.nio.file.Files;
import java.nio.file.Path;

/** The overwrite policy shared by all commands: an existing output is replaced only with {@code --force}. */
final class Outputs {

    private Outputs() {
    }

    static void checkFile(Path out, boolean force) {
        if (Files.isDirectory(out)) {
            throw new CliException(ExitCodes.BAD_INPUT, out + " is a directory; give a file name");
        }
        if (Files.exists(out) && !force) {
            throw CliException.outputExists(out);
        }
    }
}
