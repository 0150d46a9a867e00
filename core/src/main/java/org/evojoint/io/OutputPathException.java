package org.evojoint.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;

/**
 * An output path that cannot be written as a file: a directory, a special file (FIFO, device, socket), a
 * symbolic link to nothing, or a path whose parent is a file. The message is one line and starts with the path.
 * It is an {@link UncheckedIOException}, a file-system failure, as any other failure to write an output is.
 */
public final class OutputPathException extends UncheckedIOException {

    private static final long serialVersionUID = 1L;

    private final transient Path path;

    public OutputPathException(Path path, String problem) {
        super(path + ": " + problem, new IOException(problem));
        this.path = path;
    }

    public Path path() {
        return path;
    }
}
