package org.evojoint.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

import org.evojoint.cli.report.ReportFiles;
import org.evojoint.report.Report;
import org.evojoint.report.ReportBuilder;
import org.evojoint.report.SweepResults;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * {@code evojoint report SWEEP_DIR}: the paper's tables and figures from a sweep's complete cells, and a family's
 * and an ablation's.
 */
@Command(name = "report", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Write the tables (CSV, Markdown) and plots (PNG, SVG, and each plot's data as CSV) of a"
                + " sweep directory's complete cells, and index.md showing them: the per-cell table, Table III's"
                + " shape per combination, Table II, Figs. 3, 4, 5 and 9 to 11 as the sweep's varied keys call for,"
                + " and for a sweep over a family (a labelled entry) the family table and figure, with the"
                + " ablation table and figures when other keys vary beside it, and with --baseline the comparison"
                + " with another sweep over the same family (see docs/reports.md).")
final class ReportCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "SWEEP_DIR", description = "A sweep directory (or a reduced copy).")
    Path dir;

    @Option(names = {"-o", "--out"}, paramLabel = "OUT",
            description = "Directory to write into (default: SWEEP_DIR/report); files of the same names are"
                    + " replaced, an earlier report's files this one does not write are removed, others kept.")
    Path out;

    @Option(names = "--baseline", paramLabel = "BASE_DIR",
            description = "Another sweep directory over the same family, run with the same seeds: add the"
                    + " comparison table and figures, each of this sweep's choices against BASE_DIR's runs of the"
                    + " same joint, repeat and dataset seed (paired differences with their standard errors).")
    Path baseline;

    @Option(names = "--formats", paramLabel = "F[,F]", defaultValue = "png,svg",
            description = "Image formats of the plots: png, svg or both (default: ${DEFAULT-VALUE}).")
    String formats;

    @Option(names = "--fig5-cells", paramLabel = "N",
            description = "Draw Fig. 5 for the first N combinations only (default: every combination).")
    Integer fig5;

    @Override
    public Integer call() {
        // JFreeChart draws with AWT: headless, so that no display is needed (and none is touched)
        System.setProperty("java.awt.headless", "true");
        List<String> images = formats();
        if (fig5 != null && fig5 < 0) {
            throw new CliException(ExitCodes.USAGE, "--fig5-cells must be at least 0, got " + fig5);
        }
        SweepResults sweep = SweepResults.read(dir);
        Path target = out == null ? dir.resolve("report") : out;
        ReportFiles.checkDirectory(target);
        SweepResults base = baseline == null ? null : SweepResults.read(baseline);
        Report report = ReportBuilder.build(sweep, fig5 == null ? Integer.MAX_VALUE : fig5, base);
        Map<String, byte[]> files = ReportFiles.render(report, images);
        ReportFiles.write(files, target);
        spec.commandLine().getOut().println("report of " + report.completeCells() + " of " + report.totalCells()
                + " cells: " + report.tables().size() + " tables, " + report.figures().size() + " figures, "
                + files.size() + " files in " + target + "; see " + target.resolve(ReportFiles.INDEX));
        return ExitCodes.OK;
    }

    private List<String> formats() {
        List<String> list = new ArrayList<>();
        for (String f : formats.split(",", -1)) {
            String t = f.trim().toLowerCase(java.util.Locale.ROOT);
            if (!ReportFiles.FORMATS.contains(t)) {
                throw new CliException(ExitCodes.USAGE, "--formats must list " + String.join(" and/or ",
                        ReportFiles.FORMATS) + ", separated by commas, got '" + formats + "'");
            }
            if (!list.contains(t)) {
                list.add(t);
            }
        }
        return list;
    }
}
