package org.evojoint.cli;

import picocli.CommandLine.Option;

/** Options shared by the commands that run an evolution. */
final class RunOptions {

    @Option(names = {"-t", "--threads"}, paramLabel = "N",
            description = "Worker threads (default: all ${sys:evojoint.cores} cores). Results do not depend on it.")
    Integer threads;

    @Option(names = {"-q", "--quiet"}, description = "No progress display.")
    boolean quiet;

    int threads() {
        int n = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (n < 1 || n > 1024) {
            throw new CliException(ExitCodes.USAGE, "--threads must be between 1 and 1024, got " + n);
        }
        return n;
    }

    static {
        System.setProperty("evojoint.cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
    }
}
