package org.evojoint.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.io.Checks;
import org.evojoint.io.Json;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint dataset CONFIG.json --out FILE.csv}: generates every split into one CSV. */
@Command(name = "dataset", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Generate the train, validation and test splits of a configuration's dataset into one CSV,"
                + " and print a summary: counts, invalid share, excluded points, the patterns near the boundary"
                + " (with dataset.boundaryShare), PCA of the inputs.")
final class DatasetCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "CONFIG.json", description = "Run configuration (see docs/configuration.md).")
    Path config;

    @Option(names = {"-o", "--out"}, required = true, paramLabel = "FILE.csv", description = "Output CSV file.")
    Path out;

    @Option(names = {"-f", "--force"}, description = "Replace the output file if it exists.")
    boolean force;

    @Option(names = "--seed", paramLabel = "S", description = "Override dataset.seed.")
    Long seed;

    @Option(names = "--json", description = "Print the summary as JSON.")
    boolean json;

    @Override
    public Integer call() {
        RunConfig rc = ConfigReader.read(config);
        Outputs.checkFile(out, force);
        var spec0 = rc.dataset();
        if (seed != null) {
            spec0 = spec0.toBuilder().seed(seed).build();
        }
        Dataset data = DatasetGenerator.generate(rc.joint(), spec0);
        DatasetCsv.write(data, out);
        PrintWriter w = spec.commandLine().getOut();
        Pca pca = data.totalSize() >= 2 ? Pca.of(data.all()) : null; // a valid configuration may ask for 1 pattern
        if (json) {
            w.print(Json.write(summaryJson(data, pca, rc.joint(),
                    rc.dataset().boundaryFocus().orElse(null))));
        } else {
            printSummary(w, rc, data, pca);
            w.println("wrote " + out);
        }
        return ExitCodes.OK;
    }

    private void printSummary(PrintWriter w, RunConfig rc, Dataset data, Pca pca) {
        w.printf(Locale.ROOT, "dataset of %s: %s, limb %s, sampler %s, hemisphere %s, target %s%s, seed %d%n",
                config, rc.joint().constraint(), rc.limbAxis(), rc.dataset().sampler().label(),
                rc.dataset().hemisphere().label(), rc.dataset().target().label(),
                hemisphereNote(rc.dataset().targetHemisphere()), seed != null ? seed : rc.dataset().seed());
        w.printf(Locale.ROOT, "  %-10s %9s %9s %9s %9s%n", "split", "patterns", "invalid", "share", "excluded");
        for (Split s : Split.values()) {
            row(w, s.label(), data.split(s), data.excluded(s));
        }
        row(w, "all", data.all(), data.totalExcluded());
        if (rc.dataset().boundaryFocus().isPresent()) {
            nearRows(w, rc, data, rc.dataset().boundaryFocus().get());
        }
        if (pca == null) {
            w.println("PCA of the inputs: not computed, it needs at least 2 patterns");
        } else {
            PcaReport.print(w, "PCA of the inputs", pca);
        }
    }

    /**
     * {@code " on the canonical hemisphere"} after the target's name when its targets are there; nothing for the
     * default, so that the summaries of existing configurations and nets read as before.
     */
    static String hemisphereNote(TargetHemisphere h) {
        return h == TargetHemisphere.INPUT ? "" : " on the " + h.label() + " hemisphere";
    }

    /**
     * The patterns near the boundary per split, printed only with {@code dataset.boundaryShare} so that the
     * summaries of other configurations read as before.
     */
    private static void nearRows(PrintWriter w, RunConfig rc, Dataset data, BoundaryFocus focus) {
        w.printf(Locale.ROOT, "near the boundary (within %s deg; dataset.boundaryShare %s sets the train split's"
                + " share, the others are as sampled):%n", Checks.format(focus.bandDeg()),
                Checks.format(focus.share()));
        w.printf(Locale.ROOT, "  %-10s %9s %9s %9s%n", "split", "patterns", "near", "share");
        int all = 0;
        for (Split s : Split.values()) {
            int near = focus.countNear(rc.joint(), data.split(s));
            all += near;
            nearRow(w, s.label(), data.split(s).size(), near);
        }
        nearRow(w, "all", data.totalSize(), all);
    }

    private static void nearRow(PrintWriter w, String label, int size, int near) {
        w.printf(Locale.ROOT, "  %-10s %9d %9d %8.2f%%%n", label, size, near, size == 0 ? 0.0 : 100.0 * near / size);
    }

    private static void row(PrintWriter w, String label, PatternSet set, int excluded) {
        w.printf(Locale.ROOT, "  %-10s %9d %9d %8.2f%% %9d%n", label, set.size(), set.invalidCount(),
                set.isEmpty() ? 0.0 : 100 * set.invalidShare(), excluded);
    }

    /** The summary; with a boundary focus ({@code focus} not null) each split's count of near patterns too. */
    private ObjectNode summaryJson(Dataset data, Pca pca, Joint joint, BoundaryFocus focus) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("out", out.toString());
        ObjectNode splits = o.putObject("splits");
        for (Split s : Split.values()) {
            ObjectNode e = splits.putObject(s.label());
            PatternSet set = data.split(s);
            e.put("patterns", set.size());
            e.put("invalid", set.invalidCount());
            e.put("excluded", data.excluded(s));
            if (focus != null) {
                e.put("nearBoundary", focus.countNear(joint, set));
            }
        }
        o.put("excluded", data.totalExcluded());
        o.set("pca", pca == null ? o.nullNode() : PcaReport.json(pca));
        return o;
    }
}
