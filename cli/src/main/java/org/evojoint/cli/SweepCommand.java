package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import org.evojoint.evolution.RunControl;
import org.evojoint.experiment.RunDirectory;
import org.evojoint.sweep.Shard;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepException;
import org.evojoint.sweep.SweepIndex;
import org.evojoint.sweep.SweepListener;
import org.evojoint.sweep.SweepReader;
import org.evojoint.sweep.SweepRun;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint sweep SWEEP.json --out DIR}: every cell of a sweep (or of one shard), resumable. */
@Command(name = "sweep", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run a study: a base configuration with keys varied over lists of values, each combination"
                + " repeated, one run directory per cell under DIR/cells. Running the same command"
                + " again resumes: complete cells are skipped, started ones continue from their checkpoints.")
final class SweepCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SWEEP.json", description = "Sweep file (see docs/sweeps.md).")
    Path sweepFile;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "DIR", description = "Sweep directory.")
    Path out;

    @Option(names = "--shard", paramLabel = "I/N",
            description = "Run only shard I of N (1-based): the cells whose 0-based index i has i mod N = I-1."
                    + " Default: SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT (or --shard-count) when set, else"
                    + " every cell.")
    String shard;

    @Option(names = "--shard-count", paramLabel = "N",
            description = "The number of shards of a SLURM array job (instead of SLURM_ARRAY_TASK_COUNT).")
    Integer shardCount;

    @Option(names = "--breadth-first",
            description = "Run repeat 1 of every combination, then repeat 2, and so on, instead of the cells in"
                    + " index order: a study stopped early then has as many repeats of every combination."
                    + " Results do not depend on it.")
    boolean breadthFirst;

    @Option(names = {"-f", "--force"},
            description = "Use DIR even if it holds another sweep or other files, and start every cell of the"
                    + " shard anew.")
    boolean force;

    @Mixin
    RunOptions options;

    @Override
    public Integer call() {
        int threads = options.threads();
        Shard s = shard();
        Sweep sweep = Sweep.of(SweepReader.read(sweepFile));
        PrintWriter err = spec.commandLine().getErr();
        SweepProgress progress = options.quiet ? null
                : new SweepProgress(err, Progress.stderrIsTerminal(), sweep);
        Thread hook = new Thread(() -> {
            err.println();
            err.println("evojoint: interrupted; the same command resumes the sweep from the cells' last checkpoints");
            err.flush();
        });
        Runtime.getRuntime().addShutdownHook(hook);
        SweepRun.Outcome o;
        try {
            o = SweepRun.run(sweep, out, s, threads, force, breadthFirst,
                    progress == null ? SweepListener.NONE : progress, new RunControl());
        } catch (SweepRun.OccupiedException | SweepRun.InUseException | RunDirectory.LockedException
                 | RunDirectory.NotEmptyException e) {
            throw new CliException(ExitCodes.OUTPUT_EXISTS, e.getMessage());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new CliException(ExitCodes.INTERRUPTED, "interrupted; run the same command again to resume");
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
        spec.commandLine().getOut().printf(Locale.ROOT, "sweep %s%s: %d cells, %d complete before, %d completed now;"
                        + " index in %s%n", sweep.spec().name().isEmpty() ? sweepFile : sweep.spec().name(),
                s.count() > 1 ? " shard " + s : "", o.cells(), o.skipped(), o.completed(),
                out.resolve(SweepIndex.CSV));
        return ExitCodes.OK;
    }

    private Shard shard() {
        try {
            if (shardCount != null && shardCount < 1) {
                throw new SweepException("--shard-count must be at least 1, got " + shardCount);
            }
            if (shard != null) {
                return Shard.parse(shard);
            }
            Shard slurm = Shard.fromSlurm(System.getenv(), shardCount);
            if (slurm == null && shardCount != null) {
                throw new SweepException("--shard-count applies only in a SLURM array job (SLURM_ARRAY_TASK_ID);"
                        + " elsewhere give --shard I/N");
            }
            return slurm == null ? Shard.ALL : slurm;
        } catch (SweepException e) {
            throw new CliException(ExitCodes.USAGE, e.getMessage());
        }
    }
}
