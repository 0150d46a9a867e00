package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.FamilyStats;
import org.evojoint.report.FamilyCells.Group;
import org.evojoint.report.FamilyCells.Joint;
import org.evojoint.report.FamilyCells.Measure;

/**
 * The family table and figure of a sweep with a labelled entry (docs/reports.md), per choice
 * ({@link FamilyCells}):
 * <ul>
 *   <li>the table {@code family}: per joint, its runs and the mean, sample sd, min and max over its repeats of the
 *       test MSE, hidden nodes, links, endpoint error, 4-D distance and validity accuracy; then per group (cones,
 *       polygons, all) the mean over the joints of their means, the sd over the joints of their means, the sd
 *       over all the group's runs, and the min and max over those runs; at the end the paper's Table III rows
 *       (regular beside cones, irregular beside polygons) and issue 9's targets;</li>
 *   <li>the figure {@code fig-family}: per joint, in the family's order, the mean endpoint error over its repeats
 *       with one sample sd as error bar, cones and polygons as two series (per choice), the targets as levels.</li>
 * </ul>
 */
final class FamilyReport {

    /** The table's figures, in column order. */
    static final List<Measure> MEASURES = List.of(Measure.MSE, Measure.HIDDEN, Measure.LINKS, Measure.ENDPOINT,
            Measure.TRAIN_ENDPOINT, Measure.DISTANCE, Measure.ACCURACY);

    private FamilyReport() {
    }

    static Table table(FamilyCells f) {
        List<String> cols = new ArrayList<>(List.of("source"));
        cols.addAll(f.columns());
        cols.addAll(List.of(f.name(), "kind", "runs"));
        for (Measure m : MEASURES) {
            for (String st : List.of("mean", "sd", "sd over runs", "min", "max")) {
                cols.add(m.name() + " " + st);
            }
        }
        List<List<Table.Cell>> rows = new ArrayList<>();
        List<Integer> counts = new ArrayList<>();
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                List<Table.Cell> r = start("evojoint", c.shown(), j.label(), j.kind().label());
                r.add(Table.number(j.runs().size()));
                counts.add(j.runs().size());
                for (Measure m : MEASURES) {
                    Stats st = j.stats(m);
                    r.addAll(List.of(Table.number(st.mean(), 4), Table.number(st.sd()), Table.number(Double.NaN),
                            Table.number(st.min(), 4), Table.number(st.max(), 4)));
                }
                rows.add(r);
            }
            for (Group g : f.groups()) {
                List<Joint> joints = c.joints(g);
                if (joints.isEmpty()) {
                    continue;
                }
                List<Table.Cell> r = start("evojoint", c.shown(), "mean over " + joints.size()
                        + (joints.size() == 1 ? " joint" : " joints"), g.label);
                r.add(Table.number(joints.stream().mapToInt(j -> j.runs().size()).sum()));
                for (Measure m : MEASURES) {
                    FamilyStats st = FamilyStats.of(joints, m);
                    r.addAll(List.of(Table.number(st.ofMeans().mean(), 4), Table.number(st.ofMeans().sd()),
                            Table.number(st.ofRuns().sd()), Table.number(st.ofRuns().min(), 4),
                            Table.number(st.ofRuns().max(), 4)));
                }
                rows.add(r);
            }
        }
        List<String> blank = f.columns().stream().map(x -> "").toList();
        for (Group g : f.groups()) {
            if (g == Group.ALL) {
                continue;
            }
            PaperValues.TableThreeRow p = g == Group.CONES ? PaperValues.TABLE3_REGULAR : PaperValues.TABLE3_IRREGULAR;
            String ng = PaperValues.NOT_GIVEN;
            List<Table.Cell> paper = start("paper, Table III " + p.name().toLowerCase(java.util.Locale.ROOT), blank,
                    "", g.label);
            List<Table.Cell> target = start(FamilyTargets.SOURCE, blank, "", g.label);
            paper.add(Table.text("5"));
            target.add(Table.text(""));
            for (Measure m : MEASURES) {
                boolean mse = m == Measure.MSE;
                String mean = mse ? p.avgMse() : m == Measure.HIDDEN ? p.avgHidden() : m == Measure.ENDPOINT
                        ? p.avgPythag() : ng;
                for (String v : List.of(mean, ng, ng, mse ? p.minMse() : ng, mse ? p.maxMse() : ng)) {
                    paper.add(Table.text(v));
                }
                target.add(Table.text(m == Measure.ENDPOINT ? FamilyTargets.endpoint(g.shape) : ""));
                for (int i = 0; i < 4; i++) {
                    target.add(Table.text(""));
                }
            }
            rows.add(paper);
            rows.add(target);
        }
        return new Table("family", "The family: per joint and over the joints", "Test split (and, for `train endpoint"
                + " error`, the training split), best network of each complete run; endpoint error and 4-D distance for the normalised output (docs/datasets.md#metrics)."
                + " A joint's row (`" + f.name() + "`, " + ReportBuilder.repeats(counts) + " each): mean, sample"
                + " standard deviation (`sd`), min and max over its repeats. A group's row (`mean over N joints`:"
                + " the cones, the polygons, all; the kind read from each cell's constraint): `mean` is the mean"
                + " over the group's joints of their means over the repeats, `sd` the sample standard deviation"
                + " over the joints of those means, `sd over runs` the sample standard deviation over all the"
                + " group's runs, min and max over those runs." + (f.ablation() ? " Per choice of the other varied"
                + " values." : "") + " Then, marked as such, the paper's Table III rows (regular beside the cones,"
                + " irregular beside the polygons), quoted as printed, its \"Avg. Pythag. Error\" shown as the"
                + " endpoint error and its five repeats as runs (the paper's joints are not these: not like for"
                + " like), and issue 9's targets for the family mean, half the paper's Table III endpoint error: "
                + FamilyTargets.CONE_ENDPOINT + " on cones, " + FamilyTargets.POLYGON_ENDPOINT + " on polygons"
                + " (irregular joints).", cols, rows);
    }

    private static List<Table.Cell> start(String source, List<String> choice, String joint, String kind) {
        List<Table.Cell> r = new ArrayList<>(List.of(Table.text(source)));
        choice.forEach(v -> r.add(Table.text(v)));
        r.add(Table.text(joint));
        r.add(Table.text(kind));
        return r;
    }

    static Figure figure(FamilyCells f) {
        List<Figure.Series> series = new ArrayList<>();
        List<Integer> counts = new ArrayList<>();
        int m = f.choices().size();
        for (int ci = 0; ci < m; ci++) {
            Choice c = f.choices().get(ci);
            // several choices side by side at each joint, a little apart
            double offset = m == 1 ? 0 : (ci - (m - 1) / 2.0) * 0.6 / m;
            for (Group g : f.groups()) {
                if (g == Group.ALL) {
                    continue;
                }
                Figure.SeriesBuilder b = new Figure.SeriesBuilder(g.label + (m == 1 ? "" : ", " + c.label()), false,
                        Figure.Style.SCATTER);
                for (Joint j : c.joints(g)) {
                    b.add(j.position() + offset, j.stats(Measure.ENDPOINT), "");
                    counts.add(j.runs().size());
                }
                series.add(b.build());
            }
        }
        List<Figure.Level> levels = new ArrayList<>();
        for (Group g : f.groups()) {
            if (g != Group.ALL) {
                String t = FamilyTargets.endpoint(g.shape);
                levels.add(new Figure.Level(Double.parseDouble(t), FamilyTargets.SOURCE + ", " + g.label + ": " + t));
            }
        }
        return new Figure("fig-family", "The family: mean endpoint error per joint", "Per joint of the family (x, in"
                + " the family's order, named by its label): the mean endpoint error (section 3.1's Pythagorean"
                + " error, normalised output) of the best network on the test split over the joint's complete"
                + " repeats (" + ReportBuilder.repeats(counts) + " per point); error bars are one sample standard"
                + " deviation over those repeats (none for a single run). Cones and polygons as two series, the kind"
                + " read from each cell's constraint" + (m == 1 ? "" : "; one pair of series per choice of the other"
                + " varied values, set a little apart") + ". The dashed horizontal lines are issue 9's targets for"
                + " the family mean (not the paper's figures): half the paper's Table III endpoint error, "
                + FamilyTargets.CONE_ENDPOINT + " on cones and " + FamilyTargets.POLYGON_ENDPOINT + " on polygons."
                + " The paper's values are not drawn: its joints are not these.",
                Figure.Axis.categorical(f.name(), f.labels()), Figure.Axis.linear("endpoint error (mean over repeats)"),
                null, series, List.of(), levels);
    }
}
