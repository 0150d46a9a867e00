package org.evojoint.cli;

/** A failure the CLI reports as one line with a chosen exit code. */
public final class CliException extends RuntimeException {

    private static final long serialVersionUID = 1L;

    private final int exitCode;

    public CliException(int exitCode, String message) {
        super(message);
        this.exitCode = exitCode;
    }

    public int exitCode() {
        return exitCode;
    }

    public static CliException outputExists(java.nio.file.Path path) {
        return new CliException(ExitCodes.OUTPUT_EXISTS, path + " already exists; pass --force to replace it");
    }
}
