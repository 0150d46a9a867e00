package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.function.Supplier;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.ResultJson;
import org.evojoint.experiment.RunDirectory;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;

import picocli.CommandLine.Model.CommandSpec;

/** What {@code evolve} and {@code resume} share: opening the run, progress, interrupts, and the final report. */
final class EvolutionCommands {

    private EvolutionCommands() {
    }

    /** Opens a run for writing: its lock taken, leftover temporary files removed and reported on stderr. */
    static EvolutionRun openForWriting(CommandSpec spec, Supplier<EvolutionRun> opener) {
        EvolutionRun run;
        try {
            run = opener.get();
        } catch (RunDirectory.NotEmptyException | RunDirectory.LockedException e) {
            throw new CliException(ExitCodes.OUTPUT_EXISTS, e.getMessage());
        }
        if (!run.removedTemporaryFiles().isEmpty()) {
            PrintWriter err = spec.commandLine().getErr();
            err.println("evojoint: removed " + run.removedTemporaryFiles().size() + " temporary file(s) that an"
                    + " interrupted write left in " + run.directory() + ": " + names(run));
            err.flush();
        }
        return run;
    }

    private static String names(EvolutionRun run) {
        StringBuilder sb = new StringBuilder();
        for (Path p : run.removedTemporaryFiles()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(p.getFileName());
        }
        return sb.toString();
    }

    static EvolutionRun create(CommandSpec spec, RunConfig config, Path dir, boolean force) {
        return openForWriting(spec, () -> EvolutionRun.create(config, dir, force));
    }

    static int execute(CommandSpec spec, EvolutionRun run, RunOptions options, boolean json) {
        PrintWriter err = spec.commandLine().getErr();
        int threads = options.threads();
        Progress progress = options.quiet ? null : new Progress(err, Progress.stderrIsTerminal());
        Path dir = run.directory();
        // Ctrl-C or kill: the last generation's checkpoint is already on disk; say how to continue
        Thread hook = new Thread(() -> {
            err.println();
            err.println("evojoint: interrupted; the run resumes from its last completed generation with:"
                    + " ./evojoint resume " + dir);
            err.flush();
        });
        Runtime.getRuntime().addShutdownHook(hook);
        EvolutionResult result;
        try {
            result = run.run(threads, progress == null ? EvolutionListener.NONE : progress);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new CliException(ExitCodes.INTERRUPTED, "interrupted; resume with ./evojoint resume " + dir);
        } finally {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // the JVM is exiting; the hook prints the message
            }
            if (progress != null) {
                progress.finish();
            }
        }
        report(spec.commandLine().getOut(), result, run, json);
        return ExitCodes.OK;
    }

    static void report(PrintWriter out, EvolutionResult r, EvolutionRun run, boolean json) {
        Path dir = run.directory();
        if (json) {
            out.print(Json.write(ResultJson.summary(r)));
            return;
        }
        out.printf(Locale.ROOT, "best network: generation %d, fitness %.6f, %d hidden nodes, %d links, %d epochs%n",
                r.bestGeneration(), r.fitness(), r.hidden(), r.links(), r.epochs());
        RunReport.metricsTable(out, r.metrics());
        RunReport.deadZone(out, run.config(), NetFile.read(dir.resolve(EvolutionRun.BEST_NET)).deadZone(),
                DeadZoneCalibration.tail(run.config(), r.network(), run.data()));
        out.printf(Locale.ROOT, "%d generations of %d in %s (%d threads)%n", r.generations(), r.population(),
                Progress.clock(r.wallSeconds()), r.threads());
        out.println("wrote " + dir.resolve(EvolutionRun.BEST_NET) + " and " + dir.resolve(EvolutionRun.SUMMARY));
    }
}
