package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/** {@code java -jar evojoint.jar ...}: the entry point of the launcher script. */
public final class Main {

    private Main() {
    }

    public static void main(String[] args) {
        PrintWriter out = new PrintWriter(new java.io.OutputStreamWriter(System.out, StandardCharsets.UTF_8), true);
        PrintWriter err = new PrintWriter(new java.io.OutputStreamWriter(System.err, StandardCharsets.UTF_8), true);
        boolean debug = System.getenv("EVOJOINT_DEBUG") != null || Arrays.asList(args).contains("--debug");
        Thread.setDefaultUncaughtExceptionHandler((thread, e) -> uncaught(err, thread, e, debug));
        System.exit(Cli.run(out, err, args));
    }

    /**
     * A thread that dies of an exception nobody waits for. Out of memory there ends the run with the one-line
     * advice: the command may be waiting for that thread's work forever. Anything else is a bug, reported so.
     */
    static void uncaught(PrintWriter err, Thread thread, Throwable e, boolean debug) {
        if (ErrorHandler.outOfMemory(e)) {
            err.println("evojoint: " + ErrorHandler.outOfMemoryMessage());
            err.flush();
            Runtime.getRuntime().halt(ExitCodes.OUT_OF_MEMORY);
        }
        err.println("evojoint: in thread " + thread.getName() + ": " + ErrorHandler.internalErrorMessage(e));
        if (debug) {
            e.printStackTrace(err);
        }
        err.flush();
    }
}
