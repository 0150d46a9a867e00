package org.evojoint.io;

import java.nio.file.Path;

/**
 * An input file that cannot be used: missing, unreadable, or malformed. The message is one line and starts
 * with the file name.
 */
public final class InputFileException extends InputException {

    private static final long serialVersionUID = 1L;

    private final transient Path path;

    public InputFileException(Path path, String problem) {
        super(path + ": " + problem);
        this.path = path;
    }

    public InputFileException(Path path, String problem, Throwable cause) {
        super(path + ": " + problem, cause);
        this.path = path;
    }

    public Path path() {
        return path;
    }
}
