package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.report.SweepResults.Combination;

/**
 * Builds a sweep's {@link Report} from its complete cells, choosing what to show from what the sweep varies (the
 * keys of {@code sweep.json}'s {@code vary}, docs/reports.md):
 * <ul>
 *   <li>always the per-cell table and the per-combination table in Table III's shape, with the paper's Table III
 *       row of the constraint type where every cell of a combination has that type, and Fig. 5 for the first
 *       complete repeat of each combination (or of the first {@code fig5Combinations});</li>
 *   <li>{@code limb.axis} varied: Table II ({@link AlignmentTable});</li>
 *   <li>{@code constraint.radiusDeg} varied: Figs. 3 and 4, one series per combination of the other varied values
 *       ({@link RadiusFigures});</li>
 *   <li>{@code constraint.radiusDeg} and {@code dataset.hemisphere} varied, the latter over {@code as-sampled} and
 *       {@code canonical}: Figs. 9 to 11 and their table ({@link AmbiguityFigures});</li>
 *   <li>a labelled entry (a family's joints, or any entry with {@code labels}): the family table and figure
 *       ({@link FamilyReport}); with other entries varied beside it, the ablation table and figure
 *       and its per-joint paired table ({@link AblationReport}, {@link JointPairs});</li>
 *   <li>a baseline sweep given: the comparison table and figures, the sweep set against the baseline sweep's runs
 *       of the same joints and seeds ({@link SweepComparison}).</li>
 * </ul>
 * Wherever values are shown, a labelled entry's are shown by their labels ({@link SweepResults#shown}).
 */
public final class ReportBuilder {

    public static final String RADIUS = "constraint.radiusDeg";
    public static final String HEMISPHERE = "dataset.hemisphere";
    public static final String AXIS = "limb.axis";

    private ReportBuilder() {
    }

    /**
     * The report of {@code sweep}'s complete cells; Fig. 5 for the first {@code fig5Combinations} combinations
     * (at least 0). Refuses a sweep without a complete cell.
     */
    public static Report build(SweepResults sweep, int fig5Combinations) {
        return build(sweep, fig5Combinations, null);
    }

    /**
     * The report of {@code sweep}'s complete cells, and when {@code baseline} is not null the comparison table
     * and figures of the sweep set against that other sweep over the same family ({@link SweepComparison}).
     * Refuses a sweep without a complete cell, and a baseline sweep that has no family or no pair of cells with
     * the sweep.
     */
    public static Report build(SweepResults sweep, int fig5Combinations, SweepResults baseline) {
        if (fig5Combinations < 0) {
            throw new IllegalArgumentException("fig5Combinations must be at least 0, got " + fig5Combinations);
        }
        if (sweep.cells().isEmpty()) {
            throw new NoCompleteCellException(sweep);
        }
        CellDatasets data = new CellDatasets();
        List<Combination> combos = sweep.combinations();
        List<Table> tables = new ArrayList<>();
        List<Figure> figures = new ArrayList<>();
        tables.add(cellTable(sweep));
        tables.add(tableThree(sweep, combos));
        if (sweep.varies(AXIS)) {
            tables.add(AlignmentTable.of(sweep, combos, data));
        }
        if (sweep.varies(RADIUS)) {
            figures.addAll(RadiusFigures.of(sweep, combos, data));
            if (sweep.varies(HEMISPHERE)) {
                AmbiguityFigures amb = AmbiguityFigures.of(sweep, combos, data);
                if (amb != null) {
                    tables.add(amb.table());
                    figures.addAll(amb.figures());
                }
            }
        }
        FamilyCells family = FamilyCells.of(sweep);
        if (family != null) {
            tables.add(FamilyReport.table(family));
            figures.add(FamilyReport.figure(family));
            tables.add(ValidPoseReport.table(family, data));
            tables.add(SteepErrorReport.table(family, data));
            if (family.ablation()) {
                ablation(family, AblationReport.Naming.ABLATION, tables, figures);
            }
        }
        if (baseline != null) {
            ablation(SweepComparison.of(family, sweep, baseline), AblationReport.Naming.comparison(sweep, baseline),
                    tables, figures);
        }
        figures.addAll(PositionFigures.of(sweep, combos.subList(0, Math.min(fig5Combinations, combos.size())), data));
        return new Report("Report: sweep " + (sweep.name().isEmpty() ? "(unnamed)" : sweep.name()),
                introduction(sweep, combos), sweep.cells().size(), sweep.totalCells(), tables, figures);
    }

    private static void ablation(FamilyCells f, AblationReport.Naming n, List<Table> tables, List<Figure> figures) {
        tables.add(AblationReport.table(f, n));
        Table perJoint = JointPairs.table(f, n);
        if (perJoint != null) {
            tables.add(perJoint);
        }
        figures.add(AblationReport.figure(f, n));
        Figure paired = AblationReport.pairedFigure(f, n);
        if (paired != null) {
            figures.add(paired);
        }
    }

    /** Thrown for a sweep with no complete cell yet. */
    public static final class NoCompleteCellException extends org.evojoint.io.InputException {
        private static final long serialVersionUID = 1L;

        NoCompleteCellException(SweepResults s) {
            super(s.dir() + ": no complete cell yet (0 of " + s.totalCells() + " cells); nothing to report");
        }
    }

    private static String introduction(SweepResults s, List<Combination> combos) {
        int totalCombos = s.totalCells() / Math.max(1, s.repeats());
        StringBuilder sb = new StringBuilder();
        if (!s.description().isBlank()) {
            sb.append(s.description().strip()).append("\n\n");
        }
        sb.append(String.format(Locale.ROOT, "**Cells reported: %d of %d complete** (%d of %d combinations with at"
                        + " least one complete cell, %d repeats each in the sweep).%s Varied keys: %s.%n%n",
                s.cells().size(), s.totalCells(), combos.size(), totalCombos, s.repeats(),
                s.cells().size() < s.totalCells() ? " The sweep is still running or partly sharded: every figure"
                        + " is of the complete cells only, and says how many repeats each point has." : "",
                s.keys().isEmpty() ? "none (one experiment repeated)" : "`" + String.join("`, `", s.keys()) + "`"
                        + (s.labelled() ? " (labelled: " + labelled(s) + ")" : "")));
        sb.append("Every figure is evojoint's, from this sweep's cells (test split, best network of each run), unless"
                + " a row or series says it is the paper's (Jenkins and Angel, Tables II and III, quoted as printed;"
                + " the paper's figures are images whose values its text does not give). Means carry their spread"
                + " over the repeats: sample standard deviations as error bars and `±`, or min and max.\n");
        return sb.toString();
    }

    /** {@code `joint` for `limb`, `constraint`}: which keys' values the report names by labels, entry by entry. */
    static String labelled(SweepResults s) {
        List<String> parts = new ArrayList<>();
        for (SweepEntry e : s.entries()) {
            if (e.labelled()) {
                parts.add("`" + e.name() + "` for `" + String.join("`, `", e.keys()) + "`");
            }
        }
        return String.join("; ", parts);
    }

    /** The per-cell table. */
    static Table cellTable(SweepResults s) {
        List<String> cols = new ArrayList<>(List.of("id"));
        cols.addAll(s.columns());
        cols.addAll(List.of("repeat", "dataset seed", "evolution seed", "test MSE", "hidden nodes", "links",
                "epochs trained", "epoch budget", "endpoint error", "4-D distance", "endpoint error (raw)",
                "4-D distance (raw)", "validity accuracy"));
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (CellResult c : s.cells()) {
            List<Table.Cell> r = new ArrayList<>(List.of(Table.text(c.id())));
            s.shown(c).forEach(v -> r.add(Table.text(v)));
            CellSummary m = c.summary();
            r.addAll(List.of(Table.number(c.repeat()), Table.text(Long.toString(c.datasetSeed())),
                    Table.text(Long.toString(c.evolutionSeed())), Table.number(m.testMse()),
                    Table.number(m.hidden()), Table.number(m.links()), Table.number(m.epochs()),
                    Table.number(m.epochBudget()), Table.number(m.testEndpoint()),
                    Table.number(m.testDistance4d()), Table.number(m.testEndpointRaw()),
                    Table.number(m.testDistance4dRaw()), Table.number(m.testAccuracy())));
            rows.add(r);
        }
        return new Table("cells", "Every complete cell", "One row per complete cell: its varied values (as compact"
                + " JSON), seeds and the best network's figures on the test split, from its `summary.json`. Endpoint"
                + " error: the paper's Pythagorean error of section 3.1, between the limb endpoints; 4-D distance:"
                + " between the ideal and the network's quaternion (Fig. 5's caption); normalised output unless"
                + " marked raw (docs/datasets.md#metrics)." + labelNote(s), cols, rows);
    }

    /** The per-combination table in Table III's shape, with the paper's rows. */
    static Table tableThree(SweepResults s, List<Combination> combos) {
        List<String> cols = new ArrayList<>(List.of("source"));
        cols.addAll(s.columns());
        cols.add("runs");
        for (String f : List.of("test MSE", "hidden nodes", "endpoint error", "4-D distance")) {
            for (String st : List.of("min", "max", "mean", "sd")) {
                cols.add(f + " " + st);
            }
        }
        List<List<Table.Cell>> rows = new ArrayList<>();
        int lastCone = -1, lastPolygon = -1;
        for (int i = 0; i < combos.size(); i++) {
            ConstraintConfig.Shape shape = shape(combos.get(i));
            if (shape == ConstraintConfig.Shape.CONE) {
                lastCone = i;
            } else if (shape == ConstraintConfig.Shape.POLYGON) {
                lastPolygon = i;
            }
        }
        for (int i = 0; i < combos.size(); i++) {
            Combination c = combos.get(i);
            List<Table.Cell> r = new ArrayList<>(List.of(Table.text("evojoint")));
            s.shown(c.first()).forEach(v -> r.add(Table.text(v)));
            r.add(Table.number(c.cells().size()));
            for (Stats st : List.of(Stats.of(c.cells(), x -> x.summary().testMse()),
                    Stats.of(c.cells(), x -> x.summary().hidden()),
                    Stats.of(c.cells(), x -> x.summary().testEndpoint()),
                    Stats.of(c.cells(), x -> x.summary().testDistance4d()))) {
                r.addAll(List.of(Table.number(st.min()), Table.number(st.max()), Table.number(st.mean()),
                        Table.number(st.sd())));
            }
            rows.add(r);
            if (i == lastCone) {
                rows.add(paperRow(PaperValues.TABLE3_REGULAR, s.columns().size()));
            }
            if (i == lastPolygon) {
                rows.add(paperRow(PaperValues.TABLE3_IRREGULAR, s.columns().size()));
            }
        }
        return new Table("table3", "Per combination, in Table III's shape", "Test split, best network of each"
                + " complete run: min, max, mean and sample standard deviation over the runs of each combination."
                + " Where every run of a combination has a cone (a polygon), the paper's Table III regular"
                + " (irregular) row follows the last such combination, quoted as printed (its irregular minimum"
                + " 9.41E-03 is printed larger than its maximum); the paper gives one \"Avg. Pythag. Error\", shown"
                + " here as its endpoint error (section 3.1's definition), and no 4-D distance. The paper's"
                + " constraints, radius and polygon are not given, so the rows are not like for like"
                + " (docs/results.md)." + labelNote(s), cols, rows);
    }

    /** For a labelled sweep, a sentence saying that labelled values are shown by their labels; else nothing. */
    static String labelNote(SweepResults s) {
        return s.labelled() ? " Labelled values are shown by their labels: " + labelled(s) + " (the values"
                + " themselves are in the sweep's `cells.csv`)." : "";
    }

    private static ConstraintConfig.Shape shape(Combination c) {
        ConstraintConfig.Shape shape = c.first().config().constraint().shape();
        for (CellResult x : c.cells()) {
            if (x.config().constraint().shape() != shape) {
                return null;
            }
        }
        return shape;
    }

    private static List<Table.Cell> paperRow(PaperValues.TableThreeRow p, int keys) {
        String ng = PaperValues.NOT_GIVEN;
        List<Table.Cell> r = new ArrayList<>(List.of(Table.text("paper, Table III " + p.name().toLowerCase(Locale.ROOT))));
        for (int k = 0; k < keys; k++) {
            r.add(Table.text(""));
        }
        r.add(Table.text("5"));
        for (String v : List.of(p.minMse(), p.maxMse(), p.avgMse(), ng, ng, ng, p.avgHidden(), ng, ng, ng,
                p.avgPythag(), ng, ng, ng, ng, ng)) {
            r.add(Table.text(v));
        }
        return r;
    }

    /**
     * {@code limb.axis="X"} (or {@code joint=p01-concave-9v-Y}) for the values of {@code c} at the keys not in
     * {@code except} ({@link SweepResults#describe}); "" when none.
     */
    static String restLabel(SweepResults s, CellResult c, List<String> except) {
        return s.describe(c, except);
    }

    /** "2 repeats" or "2 to 5 repeats" for the numbers of runs behind the points of a figure. */
    static String repeats(List<Integer> counts) {
        int lo = counts.stream().mapToInt(Integer::intValue).min().orElse(0);
        int hi = counts.stream().mapToInt(Integer::intValue).max().orElse(0);
        return (lo == hi ? Integer.toString(lo) : lo + " to " + hi) + (hi == 1 ? " repeat" : " repeats");
    }
}
