package org.evojoint.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.evojoint.experiment.EvolutionRun;
import org.evojoint.experiment.RunView;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint resume DIR}: continues an interrupted evolution from its last checkpoint. */
@Command(name = "resume", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Continue an interrupted evolution from its last checkpoint, to the same final result an"
                + " uninterrupted run gives.")
final class ResumeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "DIR", description = "A run directory written by 'evojoint evolve'.")
    Path dir;

    @Option(names = "--json", description = "Print the summary as JSON.")
    boolean json;

    @Mixin
    RunOptions options;

    @Override
    public Integer call() {
        try (EvolutionRun run = EvolutionCommands.openForWriting(spec, () -> EvolutionRun.open(dir))) {
            if (run.isComplete()) {
                RunView view = RunView.read(dir);
                if (view.isComplete()) {
                    spec.commandLine().getErr().println("evojoint: the run in " + dir + " is already complete");
                    EvolutionCommands.report(spec.commandLine().getOut(), view.result().orElseThrow(), run, json);
                    return ExitCodes.OK;
                }
            }
            return EvolutionCommands.execute(spec, run, options, json);
        }
    }
}
