package org.evojoint.report;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;

import org.evojoint.constraint.Steepness;
import org.evojoint.correction.SteepPatterns;
import org.evojoint.dataset.PatternSet;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.netfile.NetFile;
import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.Group;
import org.evojoint.report.FamilyCells.Joint;

/**
 * The table {@code steep} of a sweep over a family (docs/reports.md): where the best networks' test error lies,
 * on the patterns where the exact correction is steep or jumps ({@link Steepness}, at its default distance) and on
 * the others. A network cannot follow a jump, so what it reaches away from them tells how much of a joint's error
 * its steep places cause.
 */
final class SteepErrorReport {

    private SteepErrorReport() {
    }

    /** One run's test patterns: how many, how many steep, and the endpoint errors summed over each kind. */
    record Split(int patterns, int steep, double errorSteep, double errorRest) {

        double steepShare() {
            return (double) steep / patterns;
        }

        double meanSteep() {
            return steep == 0 ? Double.NaN : errorSteep / steep;
        }

        double meanRest() {
            return patterns == steep ? Double.NaN : errorRest / (patterns - steep);
        }

        double errorShare() {
            return errorSteep / (errorSteep + errorRest);
        }

        double mean() {
            return (errorSteep + errorRest) / patterns;
        }

        Split plus(Split o) {
            return new Split(patterns + o.patterns, steep + o.steep, errorSteep + o.errorSteep,
                    errorRest + o.errorRest);
        }

        /** {@code cell}'s best network on {@code test}, its dataset's test split, its dead zone applied. */
        static Split of(CellResult cell, PatternSet test) {
            NetFile net = NetFile.read(cell.dir().resolve(EvolutionRun.BEST_NET));
            double[] error = PatternErrors.of(net, test, cell.config().joint().constraint().center()).endpoint();
            boolean[] steepPatterns = SteepPatterns.of(cell.config().joint(), test);
            int steep = 0;
            double es = 0, er = 0;
            for (int i = 0; i < test.size(); i++) {
                if (steepPatterns[i]) {
                    steep++;
                    es += error[i];
                } else {
                    er += error[i];
                }
            }
            return new Split(test.size(), steep, es, er);
        }
    }

    private record Column(String name, ToDoubleFunction<Split> of, boolean percent) {
    }

    private static final List<Column> COLUMNS = List.of(
            new Column("steep patterns (%)", Split::steepShare, true),
            new Column("endpoint error, steep", Split::meanSteep, false),
            new Column("endpoint error, the others", Split::meanRest, false),
            new Column("share of the error on steep patterns (%)", Split::errorShare, true),
            new Column("endpoint error, all", Split::mean, false));

    static Table table(FamilyCells f, CellDatasets data) {
        Map<String, Split> runs = new HashMap<>();
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                for (CellResult r : j.runs()) {
                    runs.put(r.id(), Split.of(r, data.dataset(r).test()));
                }
            }
        }
        List<String> cols = new ArrayList<>(f.columns());
        cols.addAll(List.of(f.name(), "kind", "runs", "test patterns"));
        COLUMNS.forEach(c -> cols.add(c.name()));
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                rows.add(row(c, j.label(), j.kind().label(), List.of(j), runs));
            }
            for (Group g : f.groups()) {
                List<Joint> joints = c.joints(g);
                if (!joints.isEmpty()) {
                    rows.add(row(c, "mean over " + joints.size() + (joints.size() == 1 ? " joint" : " joints"),
                            g.label, joints, runs));
                }
            }
        }
        return new Table("steep", "Where the error lies: the exact correction's steep places", "Test split, best"
                + " network of each complete run (its dead zone applied). A pattern is steep where the exact"
                + " correction is steep or jumps: one of eight neighbours of its limb direction "
                + Steepness.DEFAULT_DELTA_DEG + " degrees away has a corrected endpoint more than " + Steepness.FACTOR
                + " times that far from its own (the corrected endpoint jumps between the arms of a concave polygon's"
                + " pocket and on the far side of the sphere, and turns ever faster near the point opposite a cone's"
                + " centre; docs/reports.md). A network, a continuous function, can only blend across a jump. A"
                + " joint's row pools the patterns of its runs; a group's row is the mean over its joints of their"
                + " rows (for the steep patterns' error, over the joints that have any), so that its `endpoint error,"
                + " all` is the family table's mean.", cols, rows);
    }

    private static List<Table.Cell> row(Choice c, String joint, String kind, List<Joint> joints,
                                        Map<String, Split> runs) {
        List<Table.Cell> r = new ArrayList<>();
        c.shown().forEach(v -> r.add(Table.text(v)));
        r.add(Table.text(joint));
        r.add(Table.text(kind));
        List<Split> pooled = new ArrayList<>();
        int n = 0, patterns = 0;
        for (Joint j : joints) {
            Split s = null;
            for (CellResult x : j.runs()) {
                Split one = runs.get(x.id());
                s = s == null ? one : s.plus(one);
                n++;
            }
            pooled.add(s);
            patterns += s.patterns();
        }
        r.add(Table.number(n));
        r.add(Table.number(patterns));
        for (Column col : COLUMNS) {
            double scale = col.percent() ? 100 : 1;
            double[] v = pooled.stream().mapToDouble(col.of()).filter(x -> !Double.isNaN(x)).toArray();
            r.add(Table.number(v.length == 0 ? Double.NaN : scale * Stats.of(v).mean(), 4));
        }
        return r;
    }
}
