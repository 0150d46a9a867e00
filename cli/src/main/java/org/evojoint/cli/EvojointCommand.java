package org.evojoint.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The root command: a list of subcommands. */
@Command(name = "evojoint",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = "Joint constraints learned by evolved-topology neural networks (GMLPs) in quaternion space.",
        subcommands = {DatasetCommand.class, PcaCommand.class, EvolveCommand.class, ResumeCommand.class,
            SweepCommand.class, MergeCommand.class, ReportCommand.class, FamilyCommand.class, TrainCommand.class,
            EvalCommand.class, CalibrateCommand.class, CorrectCommand.class, BenchCommand.class,
            CommandLine.HelpCommand.class},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {
            "0:success",
            "1:internal error (a bug; run with --debug for the stack trace)",
            "2:bad command line",
            "3:unusable input (configuration, sweep, family spec, dataset or network file)",
            "4:file-system error",
            "5:output exists (use --force)",
            "6:out of memory (give the JVM more with EVOJOINT_JAVA_OPTS=-Xmx4g)",
            "130:interrupted"})
final class EvojointCommand implements Runnable {

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    /** Read by {@link ErrorHandler} from the parse result, at whichever level it was given. */
    @CommandLine.Option(names = "--debug", scope = CommandLine.ScopeType.INHERIT,
            description = "On an internal error, print the stack trace (as EVOJOINT_DEBUG=1 does).")
    boolean debug;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "a command is required");
    }
}
