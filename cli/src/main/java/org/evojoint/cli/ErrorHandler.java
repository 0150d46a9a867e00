package org.evojoint.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.util.Locale;

import org.evojoint.io.InputException;
import org.evojoint.io.InvalidValueException;

import picocli.CommandLine;

/**
 * Maps every failure to one line on stderr and an exit code from {@link ExitCodes}. Only the project's own input
 * exceptions ({@link InputException}: configuration, input files, constraints, ...) are bad input; anything else
 * that escapes is a bug and says so, with a hint to {@code --debug}, so that a bug is never disguised as bad
 * input. Stack traces are shown only with {@code --debug} or the environment variable {@code EVOJOINT_DEBUG}.
 */
final class ErrorHandler implements CommandLine.IExecutionExceptionHandler, CommandLine.IParameterExceptionHandler {

    @Override
    public int handleExecutionException(Exception ex, CommandLine cmd, CommandLine.ParseResult parseResult) {
        PrintWriter err = cmd.getErr();
        int code;
        String message;
        if (outOfMemory(ex)) {
            code = ExitCodes.OUT_OF_MEMORY;
            message = outOfMemoryMessage();
        } else if (ex instanceof CliException) {
            code = ((CliException) ex).exitCode();
            message = ex.getMessage();
        } else if (ex instanceof InvalidValueException) {
            code = ExitCodes.BAD_INPUT;
            message = configFile(parseResult) + ex.getMessage();
        } else if (ex instanceof InputException) {
            code = ExitCodes.BAD_INPUT;
            message = ex.getMessage();
        } else if (ex instanceof UncheckedIOException) {
            code = ExitCodes.IO_ERROR;
            message = ex.getMessage();
        } else {
            code = ExitCodes.INTERNAL_ERROR;
            message = internalErrorMessage(ex);
        }
        err.println("evojoint: " + oneLine(message));
        if (debug(parseResult)) {
            ex.printStackTrace(err);
        }
        err.flush();
        return code;
    }

    @Override
    public int handleParseException(CommandLine.ParameterException ex, String[] args) {
        CommandLine cmd = ex.getCommandLine();
        PrintWriter err = cmd.getErr();
        String name = cmd.getCommandSpec().qualifiedName();
        String message = ex.getMessage();
        if (ex instanceof CommandLine.MissingParameterException && !cmd.getUnmatchedArguments().isEmpty()) {
            // an unknown argument such as "-x" took a parameter's place; picocli blames the parameter, but the
            // argument is the cause (numbers such as -0.5 are values, never unknown options)
            message = "Unknown option: '" + cmd.getUnmatchedArguments().get(0) + "'";
        }
        err.println(name + ": " + oneLine(message) + " (see '" + name + " --help')");
        err.flush();
        return ExitCodes.USAGE;
    }

    /** "internal error: the exception in one line (run with --debug for the stack trace)". */
    static String internalErrorMessage(Throwable ex) {
        return "internal error: " + oneLine(ex.toString()) + " (run with --debug for the stack trace)";
    }

    /** Whether {@code t} or one of its causes is an {@link OutOfMemoryError} (a worker's arrives wrapped). */
    static boolean outOfMemory(Throwable t) {
        for (int depth = 0; t != null && depth < 20; t = t.getCause(), depth++) {
            if (t instanceof OutOfMemoryError) {
                return true;
            }
        }
        return false;
    }

    /** "out of memory (the JVM has 2.0 GB); give it more with EVOJOINT_JAVA_OPTS=-Xmx4g". */
    static String outOfMemoryMessage() {
        return "out of memory (the JVM has " + heap(Runtime.getRuntime().maxMemory())
                + "); give it more with EVOJOINT_JAVA_OPTS=-Xmx4g";
    }

    private static String heap(long bytes) {
        if (bytes == Long.MAX_VALUE) {
            return "no set limit";
        }
        double mb = bytes / (1024.0 * 1024);
        return mb >= 1024 ? String.format(Locale.ROOT, "%.1f GB", mb / 1024)
                : String.format(Locale.ROOT, "%.0f MB", mb);
    }

    /** {@code --debug} given at any level of the command line, or {@code EVOJOINT_DEBUG} set. */
    static boolean debug(CommandLine.ParseResult parseResult) {
        if (System.getenv("EVOJOINT_DEBUG") != null) {
            return true;
        }
        for (CommandLine.ParseResult p = parseResult; p != null; p = p.hasSubcommand() ? p.subcommand() : null) {
            if (p.hasMatchedOption("--debug")) {
                return true;
            }
        }
        return false;
    }

    /** Configuration messages ({@link org.evojoint.config.ConfigException} and others) name a key; say which file. */
    private static String configFile(CommandLine.ParseResult parseResult) {
        CommandLine.ParseResult sub = parseResult;
        while (sub.hasSubcommand()) {
            sub = sub.subcommand();
        }
        Object first = sub.matchedPositionals().isEmpty() ? null : sub.matchedPositionals().get(0).getValue();
        return first instanceof java.nio.file.Path ? first + ": " : "";
    }

    static String oneLine(String s) {
        return s == null ? "(no message)" : s.replaceAll("\\s*\\R\\s*", " ").trim();
    }
}
