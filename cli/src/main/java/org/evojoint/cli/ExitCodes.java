package org.evojoint.cli;

/** The exit codes of {@code evojoint}, one per kind of outcome, so scripts can tell them apart. */
public final class ExitCodes {

    /** Success. */
    public static final int OK = 0;
    /** A bug: something failed that should not have. */
    public static final int INTERNAL_ERROR = 1;
    /** The command line is wrong: unknown option, missing argument, bad option value. */
    public static final int USAGE = 2;
    /** An input is unusable: malformed or invalid configuration, dataset or network file. */
    public static final int BAD_INPUT = 3;
    /** Reading or writing failed at the file-system level. */
    public static final int IO_ERROR = 4;
    /** The output exists and {@code --force} was not given. */
    public static final int OUTPUT_EXISTS = 5;
    /** The JVM ran out of memory ({@code EVOJOINT_JAVA_OPTS=-Xmx...} gives it more). */
    public static final int OUT_OF_MEMORY = 6;
    /** Interrupted (Ctrl-C); work done so far is kept where the command supports resuming. */
    public static final int INTERRUPTED = 130;

    private ExitCodes() {
    }
}
