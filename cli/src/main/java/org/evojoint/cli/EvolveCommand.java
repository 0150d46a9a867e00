package org.evojoint.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.experiment.EvolutionRun;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint evolve CONFIG.json --out DIR}: a whole evolution, checkpointed after every generation. */
@Command(name = "evolve", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Evolve network topologies for a configuration (a genetic algorithm over Miller-matrix genomes,"
                + " each network trained with RPROP) and write the run to DIR: config.json and dataset.csv first,"
                + " checkpoint.json and generations.csv after every generation, best-net.json and summary.json at"
                + " the end. DIR is locked while the run writes to it.")
final class EvolveCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "CONFIG.json", description = "Run configuration (see docs/configuration.md).")
    Path config;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "DIR", description = "Run directory (new or empty).")
    Path out;

    @Option(names = "--seed", paramLabel = "S", description = "Override evolution.seed.")
    Long seed;

    @Option(names = "--generations", paramLabel = "G", description = "Override evolution.generations.")
    Integer generations;

    @Option(names = {"-f", "--force"},
            description = "Start a new run even if DIR is not empty (its run files are replaced; refused while"
                    + " another run writes there).")
    boolean force;

    @Option(names = "--json", description = "Print the summary as JSON.")
    boolean json;

    @Mixin
    RunOptions options;

    @Override
    public Integer call() {
        RunConfig rc = ConfigReader.read(config);
        if (seed != null) {
            rc = rc.toBuilder().evolution(e -> e.seed(seed)).build();
        }
        if (generations != null) {
            if (generations < 1) {
                throw new CliException(ExitCodes.USAGE, "--generations must be at least 1, got " + generations);
            }
            rc = rc.toBuilder().evolution(e -> e.generations(generations)).build();
        }
        options.threads();
        try (EvolutionRun run = EvolutionCommands.create(spec, rc, out, force)) {
            return EvolutionCommands.execute(spec, run, options, json);
        }
    }
}
