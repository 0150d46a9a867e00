package org.evojoint.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;

import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepIndex;
import org.evojoint.sweep.SweepMerge;
import org.evojoint.sweep.SweepRun;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint merge SHARD_DIR... --out DIR}: the shards of a sweep as one sweep directory. */
@Command(name = "merge", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Combine the directories of a sweep's shards into the directory an unsharded sweep writes"
                + " (byte for byte, outside DIR/local). Refuses shards of different sweeps, and cells complete in"
                + " more than one shard or in none.")
final class MergeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "SHARD_DIR", description = "Sweep directories of the shards.")
    List<Path> shards;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "DIR", description = "New or empty directory.")
    Path out;

    @Override
    public Integer call() {
        Sweep sweep;
        try {
            sweep = SweepMerge.merge(shards, out);
        } catch (SweepRun.OccupiedException e) {
            throw new CliException(ExitCodes.OUTPUT_EXISTS, e.getMessage());
        }
        spec.commandLine().getOut().println("merged " + sweep.cells().size() + " cells of " + shards.size()
                + " shard(s) into " + out + "; index in " + out.resolve(SweepIndex.CSV));
        return ExitCodes.OK;
    }
}
