package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.FamilyStats;
import org.evojoint.report.FamilyCells.Group;
import org.evojoint.report.FamilyCells.Joint;
import org.evojoint.report.FamilyCells.Measure;

/**
 * The ablation table and figure of a sweep that varies a family (a labelled entry) and other keys
 * (docs/reports.md): each combination of the other keys' values is a choice ({@link FamilyCells}), the first the
 * baseline.
 * <ul>
 *   <li>the table {@code ablation}: per choice and group (cones, polygons, all), the family mean (the mean over
 *       the joints of their means over the repeats) of the endpoint error, 4-D distance, test MSE, hidden nodes
 *       and links, each with its sample sd over the joints; and the endpoint error's paired difference, choice
 *       minus baseline, over every joint and repeat whose two cells are both complete (they share the repeat's
 *       dataset seed): its mean, sample sd and paired standard error {@code sd / sqrt(pairs)}, the joints with a
 *       pair and those whose mean difference is below zero (the choice better);</li>
 *   <li>the table {@code ablation-joints} ({@link JointPairs#table}): the same pairs per choice and joint;</li>
 *   <li>the figure {@code fig-ablation}: the choices on x, the family-mean endpoint error per group with the
 *       standard error of that mean over the joints as error bar, the baseline's as levels;</li>
 *   <li>the figure {@code fig-ablation-paired}: the choices but the baseline on x, the mean paired difference
 *       with its paired standard error as error bar, of all the joints and, where the family has both kinds, of
 *       the cones and of the polygons, zero as the level. The like-for-like comparison: the joints' spread, which
 *       the first figure's bars show, is in both sides of a pair and cancels.</li>
 * </ul>
 */
final class AblationReport {

    /** The table's family means, in column order. */
    static final List<Measure> MEASURES = List.of(Measure.ENDPOINT, Measure.DISTANCE, Measure.MSE, Measure.HIDDEN,
            Measure.LINKS);

    private AblationReport() {
    }

    /**
     * What the table and figures are called and how they say which choice is the baseline: a sweep's own
     * ablation, or a sweep set against another ({@link SweepComparison}).
     *
     * @param id       the table's name and the figures' prefix ({@code ablation}: {@code fig-ablation})
     * @param title    the titles' first word
     * @param choices  the sentence that says what the choices are and which is the baseline
     * @param axis     the figure's note on its x axis
     */
    record Naming(String id, String title, String choices, String axis) {
        static final Naming ABLATION = new Naming("ablation", "Ablation", "Each combination of the values of the"
                + " keys varied beside the family is a choice; the first (every key at its first value, as the sweep"
                + " file lists them) is the baseline", "each combination of the values varied beside the family, in"
                + " the sweep's order; the first is the baseline");

        /** The naming of {@code sweep} set against {@code base}. */
        static Naming comparison(SweepResults sweep, SweepResults base) {
            return new Naming("comparison", "Comparison", "Each choice of the sweep " + quoted(sweep) + ", each"
                    + " combination of the values varied beside the family or the sweep itself when only the family"
                    + " varies, is set against the baseline: the runs of the sweep " + quoted(base) + ", its first"
                    + " choice, that pair with one of the sweep's, the same joint (label, limb axis and constraint)"
                    + " and repeat with the same dataset seed", "first the baseline sweep's runs, then the sweep's"
                    + " choices in its order");
        }

        private static String quoted(SweepResults s) {
            return "`" + SweepComparison.name(s) + "` (`" + s.dir() + "`)";
        }

        String figure() {
            return "fig-" + id;
        }
    }

    /**
     * The endpoint error's paired differences of one choice and group against the baseline: every difference,
     * and per joint with a pair the mean of its differences.
     */
    record Pairs(List<Double> differences, List<Double> perJoint) {
        Pairs {
            differences = List.copyOf(differences);
            perJoint = List.copyOf(perJoint);
        }

        static Pairs of(Choice c, Choice baseline, Group g) {
            List<Double> all = new ArrayList<>(), perJoint = new ArrayList<>();
            for (Joint j : c.joints(g)) {
                JointPairs p = JointPairs.of(j, baseline.joint(j.position()));
                if (!p.isEmpty()) {
                    all.addAll(p.differences());
                    perJoint.add(p.pairs().stats().mean());
                }
            }
            return new Pairs(all, perJoint);
        }

        /** The mean and sd of the differences, or null when there are none. */
        Stats stats() {
            return differences.isEmpty() ? null : Stats.of(differences, d -> d);
        }

        /** The paired standard error: the sd of the differences over the root of their number (NaN below 2). */
        double standardError() {
            return differences.size() < 2 ? Double.NaN : stats().sd() / Math.sqrt(differences.size());
        }

        /** The joints whose mean difference is below zero: where the choice's endpoint error is lower. */
        int better() {
            return (int) perJoint.stream().filter(d -> d < 0).count();
        }
    }

    static Table table(FamilyCells f, Naming n) {
        List<String> cols = new ArrayList<>(f.columns());
        cols.addAll(List.of("baseline", "kind", "joints", "runs"));
        for (Measure m : MEASURES) {
            cols.add(m.name() + " mean");
            cols.add(m.name() + " sd over joints");
        }
        cols.addAll(List.of("pairs", "endpoint difference mean", "endpoint difference sd",
                "endpoint difference paired SE", "joints paired", "joints better"));
        Choice baseline = baseline(f);
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (Choice c : f.choices()) {
            for (Group g : f.groups()) {
                List<Joint> joints = c.joints(g);
                if (joints.isEmpty()) {
                    continue;
                }
                List<Table.Cell> r = new ArrayList<>();
                c.shown().forEach(v -> r.add(Table.text(v)));
                r.add(Table.text(c.baseline() ? "yes" : ""));
                r.add(Table.text(g.label));
                r.add(Table.number(joints.size()));
                r.add(Table.number(joints.stream().mapToInt(j -> j.runs().size()).sum()));
                for (Measure m : MEASURES) {
                    Stats st = FamilyStats.of(joints, m).ofMeans();
                    r.add(Table.number(st.mean(), 4));
                    r.add(Table.number(st.sd()));
                }
                Pairs p = baseline == null || c.baseline() ? null : Pairs.of(c, baseline, g);
                Stats d = p == null ? null : p.stats();
                r.add(Table.number(p == null ? Double.NaN : p.differences().size()));
                r.add(Table.number(d == null ? Double.NaN : d.mean(), 4));
                r.add(Table.number(d == null ? Double.NaN : d.sd()));
                r.add(Table.number(d == null ? Double.NaN : p.standardError()));
                r.add(Table.number(p == null ? Double.NaN : p.perJoint().size()));
                r.add(Table.number(p == null ? Double.NaN : p.better()));
                rows.add(r);
            }
        }
        return new Table(n.id(), n.title() + ": each choice over the family", n.choices()
                + (baseline == null ? ", which has no complete run yet" : "")
                + ". Per choice and group of joints (the cones, the polygons, all; the kind read from each cell's"
                + " constraint), over its joints with a complete run: the family mean, the mean over the joints of"
                + " each joint's mean over its repeats, of the test split's endpoint error and 4-D distance"
                + " (normalised output), test MSE, hidden nodes and links of the best network, each with the sample"
                + " standard deviation over the joints of those means. The endpoint difference is paired: the"
                + " choice's endpoint error minus the baseline's, per joint and repeat where both cells are complete"
                + " (`pairs`; the two share the repeat's dataset seed, so the same sampler stream); its mean, sample"
                + " standard deviation, and paired standard error, that standard deviation over the square root of"
                + " the number of pairs (which treats the pairs as independent, although those of one joint share"
                + " the joint). `joints paired`: the joints with a pair; `joints better`: those whose mean paired"
                + " difference is below zero (a lower endpoint error than the baseline's). All evojoint's.",
                cols, rows);
    }

    /** The baseline choice, or null when it has no complete cell. */
    static Choice baseline(FamilyCells f) {
        return f.choices().get(0).baseline() ? f.choices().get(0) : null;
    }

    static Figure figure(FamilyCells f, Naming n) {
        List<String> names = new ArrayList<>();
        f.choices().forEach(c -> names.add(c.label()));
        List<Group> groups = f.groups().stream().filter(g -> g != Group.ALL).toList();
        List<Figure.Series> series = new ArrayList<>();
        List<Integer> counts = new ArrayList<>();
        for (int gi = 0; gi < groups.size(); gi++) {
            Group g = groups.get(gi);
            // the groups a little apart at each choice, so that their error bars do not cover each other
            double offset = groups.size() == 1 ? 0 : (gi - 0.5) * 0.2;
            List<Figure.Point> points = new ArrayList<>();
            for (int ci = 0; ci < f.choices().size(); ci++) {
                List<Joint> joints = f.choices().get(ci).joints(g);
                if (!joints.isEmpty()) {
                    FamilyStats st = FamilyStats.of(joints, Measure.ENDPOINT);
                    points.add(new Figure.Point(ci + offset, st.ofMeans().mean(), st.standardError(), ""));
                    counts.add(joints.size());
                }
            }
            series.add(new Figure.Series(g.label, false, Figure.Style.SCATTER, points));
        }
        List<Figure.Level> levels = new ArrayList<>();
        Choice baseline = baseline(f);
        if (baseline != null) {
            for (Group g : groups) {
                List<Joint> joints = baseline.joints(g);
                if (!joints.isEmpty()) {
                    double mean = FamilyStats.of(joints, Measure.ENDPOINT).ofMeans().mean();
                    levels.add(new Figure.Level(mean, "baseline, " + g.label + ": " + Table.format(mean, 4)));
                }
            }
        }
        int lo = counts.stream().mapToInt(Integer::intValue).min().orElse(0);
        int hi = counts.stream().mapToInt(Integer::intValue).max().orElse(0);
        String joints = lo == hi ? Integer.toString(lo) : lo + " to " + hi;
        return new Figure(n.figure(), n.title() + ": family-mean endpoint error per choice", "Per choice (x, "
                + n.axis() + "): the family-mean endpoint error (section 3.1's Pythagorean error, normalised output,"
                + " test split), the mean over the joints of each joint's mean over its complete repeats, of the"
                + " cones and of the polygons (the kind read from each cell's constraint), the two series set a"
                + " little apart; " + joints + " joints per point. Error bars are the standard error of that mean"
                + " over the joints: the sample standard deviation over the joints of their means over the square"
                + " root of their number (none for a single joint). The dashed horizontal lines are the baseline's"
                + " family means. All evojoint's.",
                Figure.Axis.categorical("choice", names), Figure.Axis.linear("endpoint error (family mean)"), null,
                series, List.of(), levels);
    }

    /** The paired figure, or null when there is no baseline or no other choice with a pair. */
    static Figure pairedFigure(FamilyCells f, Naming n) {
        Choice baseline = baseline(f);
        if (baseline == null || f.choices().size() < 2) {
            return null;
        }
        List<Choice> others = f.choices().subList(1, f.choices().size());
        List<String> names = others.stream().map(Choice::label).toList();
        List<Group> kinds = f.groups().stream().filter(g -> g != Group.ALL).toList();
        if (kinds.isEmpty()) {
            return null;
        }
        // the kinds apart only where there are two; with one, "all" is that kind
        List<Group> groups = kinds.size() > 1 ? f.groups() : List.of(Group.ALL);
        List<Figure.Series> series = new ArrayList<>();
        int pairs = 0;
        for (int gi = 0; gi < groups.size(); gi++) {
            Group g = groups.get(gi);
            double offset = groups.size() == 1 ? 0 : (gi - (groups.size() - 1) / 2.0) * 0.2;
            List<Figure.Point> points = new ArrayList<>();
            for (int ci = 0; ci < others.size(); ci++) {
                Pairs p = Pairs.of(others.get(ci), baseline, g);
                if (!p.differences().isEmpty()) {
                    points.add(new Figure.Point(ci + offset, p.stats().mean(), p.standardError(), ""));
                    pairs += g == Group.ALL ? p.differences().size() : 0;
                }
            }
            series.add(new Figure.Series(groups.size() == 1 ? kinds.get(0).label : g.label, false,
                    Figure.Style.SCATTER, points));
        }
        if (pairs == 0) {
            return null;
        }
        return new Figure(n.figure() + "-paired", n.title() + ": each choice's paired difference from the baseline",
                "Per choice but the baseline (x, in the sweep's order): the mean over its pairs of the test split's"
                + " endpoint error (normalised output) minus the baseline's, a pair being a joint and repeat where"
                + " both cells are complete (they share the repeat's dataset seed, so the same validation and test"
                + " orientations); below zero the choice is better. Error bars are the paired standard error, the"
                + " differences' sample standard deviation over the square root of their number (none for a single"
                + " pair), which treats the pairs as independent. " + (groups.size() == 1 ? "Over the sweep's "
                + kinds.get(0).label + " of the family." : "Over all the joints, and over the cones and the"
                + " polygons apart, the three series set a little apart.") + " The like-for-like comparison: the"
                + " joints' spread, which the error bars of `" + n.figure() + "` show, is in both sides of a pair. The"
                + " `" + n.id() + "` table gives the numbers. All evojoint's.",
                Figure.Axis.categorical("choice", names),
                Figure.Axis.linear("endpoint error difference, choice - baseline"), null, series, List.of(),
                List.of(new Figure.Level(0, "baseline")));
    }
}
