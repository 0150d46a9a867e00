package org.evojoint.cli;

import java.io.PrintWriter;

import picocli.CommandLine;

/** Builds the command line; tests call {@link #create} with their own writers and run commands in-process. */
public final class Cli {

    private Cli() {
    }

    public static CommandLine create(PrintWriter out, PrintWriter err) {
        return configure(new CommandLine(new EvojointCommand()), out, err);
    }

    /** {@code cmd} with the writers, the error handling and the usage settings of evojoint. */
    static CommandLine configure(CommandLine cmd, PrintWriter out, PrintWriter err) {
        ErrorHandler handler = new ErrorHandler();
        cmd.setOut(out);
        cmd.setErr(err);
        cmd.setExecutionExceptionHandler(handler);
        cmd.setParameterExceptionHandler(handler);
        cmd.setCaseInsensitiveEnumValuesAllowed(true);
        cmd.setUsageHelpAutoWidth(true);
        return cmd;
    }

    public static int run(PrintWriter out, PrintWriter err, String... args) {
        return run(create(out, err), args);
    }

    /**
     * Runs {@code cmd}. picocli hands exceptions to the {@link ErrorHandler} but lets errors through, so an
     * {@link OutOfMemoryError} of the command's own thread is caught here.
     */
    static int run(CommandLine cmd, String... args) {
        int code;
        try {
            code = cmd.execute(args);
        } catch (OutOfMemoryError e) {
            cmd.getErr().println("evojoint: " + ErrorHandler.outOfMemoryMessage());
            code = ExitCodes.OUT_OF_MEMORY;
        }
        cmd.getOut().flush();
        cmd.getErr().flush();
        return code;
    }
}
