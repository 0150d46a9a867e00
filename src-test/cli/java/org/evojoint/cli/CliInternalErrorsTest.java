package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.function.Supplier;

import org.evojoint.config.ConfigException;
import org.junit.jupiter.api.Test;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * A bug is reported as one: only the project's own input exceptions are bad input (exit 3); a bare
 * IllegalArgumentException, IllegalStateException or NullPointerException is an internal error (exit 1) with a
 * hint to {@code --debug}, which prints the stack trace. Out of memory is one line with advice and exit 6.
 */
class CliInternalErrorsTest {

    /** A command whose work throws what the test gives it, run with evojoint's own error handling. */
    @Command(name = "evojoint", subcommands = Throwing.Fail.class)
    static final class Throwing {
        static Supplier<Throwable> failure;

        @CommandLine.Option(names = "--debug", scope = CommandLine.ScopeType.INHERIT)
        boolean debug;

        @Command(name = "fail")
        static final class Fail implements Runnable {
            @Override
            public void run() {
                Throwable t = failure.get();
                if (t instanceof RuntimeException r) {
                    throw r;
                }
                throw (Error) t;
            }
        }
    }

    private static CliRun run(Supplier<Throwable> failure, String... args) {
        Throwing.failure = failure;
        StringWriter out = new StringWriter(), err = new StringWriter();
        CommandLine cmd = Cli.configure(new CommandLine(new Throwing()), new PrintWriter(out), new PrintWriter(err));
        int code = Cli.run(cmd, args);
        return new CliRun(code, out.toString(), err.toString());
    }

    @Test
    void bareExceptionsFromCoreAreInternalErrors() {
        assumeTrue(System.getenv("EVOJOINT_DEBUG") == null, "EVOJOINT_DEBUG asks for stack traces");
        for (RuntimeException bug : new RuntimeException[] {new IllegalArgumentException("split sizes must be even"),
                new IllegalStateException("no clear path"), new NullPointerException("target")}) {
            CliRun r = run(() -> bug, "fail");

            assertThat(r.exitCode()).as(r.err()).isEqualTo(ExitCodes.INTERNAL_ERROR);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).startsWith("evojoint: internal error: " + bug.getClass().getName() + ": "
                    + bug.getMessage()).contains("(run with --debug for the stack trace)").doesNotContain("\tat ");
        }
    }

    @Test
    void projectInputExceptionsAreBadInput() {
        CliRun r = run(() -> new ConfigException("evolution.population", "must be an integer in [2, 100000], got 1"),
                "fail");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.BAD_INPUT);
        assertThat(r.err()).isEqualTo("evojoint: evolution.population: must be an integer in [2, 100000], got 1"
                + System.lineSeparator());
    }

    @Test
    void debugPrintsTheStackTraceAtEitherLevel() {
        for (String[] args : new String[][] {{"--debug", "fail"}, {"fail", "--debug"}}) {
            CliRun r = run(() -> new IllegalStateException("a bug"), args);

            assertThat(r.exitCode()).isEqualTo(ExitCodes.INTERNAL_ERROR);
            assertThat(r.errLines().get(0)).startsWith("evojoint: internal error: java.lang.IllegalStateException");
            assertThat(r.err()).contains("\tat org.evojoint.cli.CliInternalErrorsTest");
        }
    }

    @Test
    void outOfMemoryIsOneLineWithAdvice() {
        CliRun r = run(() -> new OutOfMemoryError("Java heap space"), "fail");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OUT_OF_MEMORY);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.err()).matches("evojoint: out of memory \\(the JVM has [0-9.]+ [MG]B\\); give it more with"
                + " EVOJOINT_JAVA_OPTS=-Xmx4g\\R");
    }

    @Test
    void outOfMemoryInAWorkerThreadIsRecognisedThroughItsWrapping() throws Exception {
        ExecutorService pool = Executors.newSingleThreadExecutor();
        Future<?> f = pool.submit(() -> {
            throw new OutOfMemoryError("Java heap space");
        });
        Throwable wrapped;
        try {
            f.get();
            throw new AssertionError("no failure");
        } catch (ExecutionException e) {
            wrapped = new IllegalStateException(e.getCause()); // as the population evaluator rethrows it
        } finally {
            pool.shutdown();
        }
        Throwable w = wrapped;

        CliRun r = run(() -> w, "fail");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.OUT_OF_MEMORY);
        assertThat(r.err()).startsWith("evojoint: out of memory").doesNotContain("internal error");
    }

    @Test
    void aThreadDyingOfABugSaysSoInOneLine() {
        StringWriter err = new StringWriter();

        Main.uncaught(new PrintWriter(err), new Thread("worker-3"), new IllegalStateException("lost"), false);

        assertThat(err.toString()).isEqualTo("evojoint: in thread worker-3: internal error:"
                + " java.lang.IllegalStateException: lost (run with --debug for the stack trace)" + System.lineSeparator());
    }

    @Test
    void rootHelpListsDebugAndTheExitCodes() {
        CliRun r = CliRun.of("--help");

        assertThat(r.out()).contains("--debug").containsPattern("\\R  1 +internal error").containsPattern("\\R  6 +out of memory");
    }
}
