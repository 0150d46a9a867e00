package org.evojoint.cli;

import java.io.PrintWriter;

import picocli.CommandLine;

/** Builds the command line; tests call {@link #create} with their own writers and run commands in-process. */
public final class Cli {

    private Cli() {
    }

    public static CommandLine create(PrintWriter out, PrintWriter err) {
        ErrorHandler handler = new ErrorHandler();
        CommandLine cmd = new CommandLine(new EvojointCommand());
        cmd.setOut(out);
        cmd.setErr(err);
        cmd.setExecutionExceptionHandler(handler);
        cmd.setParameterExceptionHandler(handler);
        cmd.setCaseInsensitiveEnumValuesAllowed(true);
        cmd.setUsageHelpAutoWidth(true);
        return cmd;
    }

    public static int run(PrintWriter out, PrintWriter err, String... args) {
        int code = create(out, err).execute(args);
        out.flush();
        err.flush();
        return code;
    }
}
