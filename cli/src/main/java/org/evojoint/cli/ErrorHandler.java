package org.evojoint.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;

import org.evojoint.config.ConfigException;
import org.evojoint.io.InputFileException;

import picocli.CommandLine;

/**
 * Maps every failure to one line on stderr and an exit code from {@link ExitCodes}. Stack traces are shown
 * only when the environment variable {@code EVOJOINT_DEBUG} is set.
 */
final class ErrorHandler implements CommandLine.IExecutionExceptionHandler, CommandLine.IParameterExceptionHandler {

    @Override
    public int handleExecutionException(Exception ex, CommandLine cmd, CommandLine.ParseResult parseResult) {
        PrintWriter err = cmd.getErr();
        int code;
        String message;
        if (ex instanceof CliException) {
            code = ((CliException) ex).exitCode();
            message = ex.getMessage();
        } else if (ex instanceof ConfigException) {
            code = ExitCodes.BAD_INPUT;
            message = configFile(parseResult) + ex.getMessage();
        } else if (ex instanceof InputFileException) {
            code = ExitCodes.BAD_INPUT;
            message = ex.getMessage();
        } else if (ex instanceof UncheckedIOException) {
            code = ExitCodes.IO_ERROR;
            message = ex.getMessage();
        } else if (ex instanceof IllegalArgumentException) {
            code = ExitCodes.BAD_INPUT;
            message = ex.getMessage();
        } else {
            code = ExitCodes.INTERNAL_ERROR;
            message = "internal error: " + ex + " (set EVOJOINT_DEBUG=1 for details)";
        }
        err.println("evojoint: " + oneLine(message));
        if (System.getenv("EVOJOINT_DEBUG") != null) {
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

    /** Configuration messages name a key; say which file it is in. */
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
