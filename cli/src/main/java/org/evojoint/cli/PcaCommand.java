package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.io.Json;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint pca FILE.csv}: principal component analysis of a dataset file's inputs. */
@Command(name = "pca", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Print the principal component analysis of the input quaternions of a dataset CSV.")
final class PcaCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE.csv", description = "Dataset file written by 'evojoint dataset'.")
    Path file;

    @Option(names = "--split", paramLabel = "SPLIT", defaultValue = "all",
            description = "Which patterns: train, validation, test or all (default: ${DEFAULT-VALUE}).")
    String split;

    @Option(names = "--convention", paramLabel = "C", defaultValue = "centred",
            description = "The matrix decomposed: centred (sample covariance) or uncentred (second moment about"
                    + " the origin) (default: ${DEFAULT-VALUE}).")
    String convention;

    @Option(names = "--json", description = "Print the result as JSON.")
    boolean json;

    @Override
    public Integer call() {
        Split only = split.equals("all") ? null : Split.fromLabel(split);
        if (only == null && !split.equals("all")) {
            throw new CliException(ExitCodes.USAGE, "--split must be " + String.join(", ", Split.labels())
                    + " or all, got '" + split + "'");
        }
        PcaConvention matrix = PcaConvention.fromLabel(convention);
        if (matrix == null) {
            throw new CliException(ExitCodes.USAGE, "--convention must be " + String.join(" or ",
                    PcaConvention.labels()) + ", got '" + convention + "'");
        }
        Dataset data = DatasetCsv.read(file);
        PatternSet set = only == null ? data.all() : data.split(only);
        if (set.size() < 2) {
            throw new CliException(ExitCodes.BAD_INPUT, file + ": the " + split + " patterns number " + set.size()
                    + "; PCA needs at least 2");
        }
        Pca pca = Pca.of(set, matrix);
        PrintWriter w = spec.commandLine().getOut();
        if (json) {
            w.print(Json.write(PcaReport.json(pca)));
        } else {
            PcaReport.print(w, (matrix == PcaConvention.UNCENTRED ? "Uncentred PCA" : "PCA") + " of the " + (only == null ? "" : split + " ") + "inputs of " + file, pca);
        }
        return ExitCodes.OK;
    }
}
