package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.evolution.EvolutionListener;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.RunDirectory;
import org.evojoint.io.Json;

import picocli.CommandLine.Model.CommandSpec;

/** What {@code evolve} and {@code resume} share: running with progress, interrupts, and the final report. */
final class EvolutionCommands {

    private EvolutionCommands() {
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
        ObjectNode summary;
        try {
            summary = run.run(threads, progress == null ? EvolutionListener.NONE : progress);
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
        report(spec.commandLine().getOut(), summary, dir, json);
        return ExitCodes.OK;
    }

    static void report(PrintWriter out, JsonNode summary, Path dir, boolean json) {
        if (json) {
            out.print(Json.write(summary));
            return;
        }
        JsonNode net = summary.get("network");
        out.printf(Locale.ROOT, "best network: generation %d, fitness %.6f, %d hidden nodes, %d links, %d epochs%n",
                summary.get("bestGeneration").asInt(), summary.get("fitness").asDouble(), net.get("hidden").asInt(),
                net.get("links").asInt(), net.get("epochs").asInt());
        RunReport.metricsTable(out, summary.get("metrics"));
        out.printf(Locale.ROOT, "%d generations of %d in %s (%d threads)%n", summary.get("generations").asInt(),
                summary.get("population").asInt(), Progress.clock(summary.get("wallSeconds").asDouble()),
                summary.get("threads").asInt());
        out.println("wrote " + dir.resolve(EvolutionRun.BEST_NET) + " and " + dir.resolve(EvolutionRun.SUMMARY));
    }

    static EvolutionRun create(org.evojoint.config.RunConfig config, Path dir, boolean force) {
        try {
            return EvolutionRun.create(config, dir, force);
        } catch (RunDirectory.NotEmptyException e) {
            throw new CliException(ExitCodes.OUTPUT_EXISTS, e.getMessage());
        }
    }
}
