package org.evojoint.report;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.report.SweepResults.Combination;

/**
 * Figs. 9 to 11 and their table, for a sweep over the cone radius and the hemisphere mode: the ambiguous (AMB)
 * datasets are the {@code as-sampled} ones, the non-ambiguous (non-AMB) the {@code canonical} ones (mapped to
 * {@code w >= 0}; docs/paper-datasets.md). An AMB and a non-AMB run of one radius and one repeat share their
 * dataset seed, so their training inputs are the same draws, mapped or not; their centred PCAs (the AMB against
 * the non-AMB, {@link PcaComparison}) are compared per repeat, and the comparisons averaged over the repeats with
 * both runs complete. The MSEs are those of all the complete runs of each combination.
 *
 * @param table   per radius: mapped share, PC-matrix difference, angles, contribution changes, both MSEs
 * @param figures Figs. 9, 10 and 11
 */
record AmbiguityFigures(Table table, List<Figure> figures) {

    private static final String AMB = HemisphereMode.AS_SAMPLED.label(), NON = HemisphereMode.CANONICAL.label();

    /** The figures, or null when the sweep's hemisphere modes do not include both AMB and non-AMB runs. */
    static AmbiguityFigures of(SweepResults s, List<Combination> combos, CellDatasets data) {
        Map<String, List<Combination>> groups = RadiusFigures.groups(s, combos,
                List.of(ReportBuilder.RADIUS, ReportBuilder.HEMISPHERE));
        List<Row> rows = new ArrayList<>();
        for (Map.Entry<String, List<Combination>> g : groups.entrySet()) {
            Map<Double, Combination[]> byRadius = new LinkedHashMap<>();
            for (Combination c : g.getValue()) {
                HemisphereMode h = c.first().config().dataset().hemisphere();
                int side = h == HemisphereMode.AS_SAMPLED ? 0 : h == HemisphereMode.CANONICAL ? 1 : -1;
                if (side >= 0) {
                    byRadius.computeIfAbsent(c.first().radiusDeg(), r -> new Combination[2])[side] = c;
                }
            }
            byRadius.forEach((r, pair) -> {
                if (pair[0] != null && pair[1] != null) {
                    Row row = row(g.getKey(), r, pair[0], pair[1], data);
                    if (row != null) {
                        rows.add(row);
                    }
                }
            });
        }
        if (rows.isEmpty()) {
            return null;
        }
        return new AmbiguityFigures(table(s, rows), figures(rows));
    }

    /** One radius of one group: the per-repeat comparisons of its paired runs and both combinations' MSEs. */
    private record Row(String group, double radius, List<PcaComparison> pairs, Stats mapped, Stats ambMse,
                       Stats nonMse) {
        Stats difference() {
            return Stats.of(pairs, PcaComparison::difference);
        }

        Stats angle(int i) {
            return Stats.of(pairs, p -> p.angleDeg()[i]);
        }

        Stats change(int i) {
            return Stats.of(pairs, p -> p.contributionChange()[i]);
        }
    }

    private static Row row(String group, double radius, Combination amb, Combination non, CellDatasets data) {
        List<PcaComparison> pairs = new ArrayList<>();
        List<Double> mapped = new ArrayList<>();
        for (CellResult a : amb.cells()) {
            for (CellResult n : non.cells()) {
                if (a.repeat() == n.repeat()) {
                    pairs.add(PcaComparison.of(data.trainingPca(a, PcaConvention.CENTRED),
                            data.trainingPca(n, PcaConvention.CENTRED)));
                    mapped.add(negativeShare(data.dataset(a).train()));
                }
            }
        }
        if (pairs.isEmpty()) {
            return null;
        }
        return new Row(group, radius, pairs, Stats.of(mapped, Double::doubleValue),
                Stats.of(amb.cells(), x -> x.summary().testMse()), Stats.of(non.cells(), x -> x.summary().testMse()));
    }

    /** The share of inputs with {@code w < 0}: those that mapping to {@code w >= 0} changes. */
    static double negativeShare(PatternSet set) {
        int k = 0;
        double[] w = set.inputs()[0];
        for (int i = 0; i < set.size(); i++) {
            if (w[i] < 0) {
                k++;
            }
        }
        return k / (double) set.size();
    }

    private static Table table(SweepResults s, List<Row> rows) {
        boolean groups = rows.stream().anyMatch(r -> !r.group().isEmpty());
        List<String> cols = new ArrayList<>(List.of("radius"));
        if (groups) {
            cols.add("other values");
        }
        cols.addAll(List.of("pairs", "mapped share (AMB, w < 0)", "PC-matrix difference mean", "sd",
                "PC1 angle mean", "PC2 angle mean", "PC3 angle mean", "PC1 contribution change",
                "PC2 contribution change", "PC3 contribution change", "AMB runs", "AMB test MSE mean", "sd",
                "non-AMB runs", "non-AMB test MSE mean", "sd"));
        List<List<Table.Cell>> out = new ArrayList<>();
        for (Row r : rows) {
            List<Table.Cell> c = new ArrayList<>(List.of(Table.number(r.radius())));
            if (groups) {
                c.add(Table.text(r.group()));
            }
            c.add(Table.number(r.pairs().size()));
            c.add(Table.number(r.mapped().mean()));
            c.add(Table.number(r.difference().mean(), 4));
            c.add(Table.number(r.difference().sd()));
            for (int i = 0; i < 3; i++) {
                c.add(Table.number(r.angle(i).mean()));
            }
            for (int i = 0; i < 3; i++) {
                c.add(Table.number(r.change(i).mean()));
            }
            c.addAll(List.of(Table.number(r.ambMse().n()), Table.number(r.ambMse().mean()),
                    Table.number(r.ambMse().sd()), Table.number(r.nonMse().n()), Table.number(r.nonMse().mean()),
                    Table.number(r.nonMse().sd())));
            out.add(c);
        }
        return new Table("amb", "AMB against non-AMB, per radius (Figs. 9 to 11)", "AMB: `dataset.hemisphere`"
                + " `as-sampled` (quaternions on both sides of the hypersphere); non-AMB: `canonical` (mapped to"
                + " w >= 0). Per radius, over the repeats whose AMB and non-AMB runs are both complete (\"pairs\";"
                + " the two share the repeat's dataset seed, so their training inputs are the same draws): the"
                + " share of AMB training inputs with w < 0 (those mapping changes), the Frobenius norm of the"
                + " difference of the two centred PCAs' 4x4 principal-component matrices (eigenvectors"
                + " sign-aligned first), the rotation angle `2 acos |<a_i, b_i>|` in degrees between corresponding"
                + " components, and each component's contribution, AMB minus non-AMB, in percentage points; means"
                + " over the pairs. The MSEs are over every complete run of each combination. All evojoint's: the"
                + " paper gives these only as figures.", cols, out);
    }

    private static List<Figure> figures(List<Row> rows) {
        Map<String, List<Row>> byGroup = new LinkedHashMap<>();
        rows.forEach(r -> byGroup.computeIfAbsent(r.group(), k -> new ArrayList<>()).add(r));
        List<Figure.Series> f9 = new ArrayList<>(), f10 = new ArrayList<>(), f11 = new ArrayList<>();
        List<Integer> counts = new ArrayList<>();
        for (Map.Entry<String, List<Row>> g : byGroup.entrySet()) {
            String suffix = g.getKey().isEmpty() ? "" : ", " + g.getKey();
            Figure.SeriesBuilder a9 = new Figure.SeriesBuilder("AMB test MSE" + suffix, false, Figure.Style.LINE);
            Figure.SeriesBuilder n9 = new Figure.SeriesBuilder("non-AMB test MSE" + suffix, false, Figure.Style.LINE);
            List<Figure.SeriesBuilder> angles = new ArrayList<>(), changes = new ArrayList<>();
            for (int i = 0; i < 3; i++) {
                angles.add(new Figure.SeriesBuilder("PC" + (i + 1) + " angle" + suffix, false, Figure.Style.LINE));
                changes.add(new Figure.SeriesBuilder("PC" + (i + 1) + " contribution change" + suffix, false,
                        Figure.Style.LINE));
            }
            Figure.SeriesBuilder a10 = new Figure.SeriesBuilder("AMB test MSE" + suffix, true, Figure.Style.LINE);
            Figure.SeriesBuilder n10 = new Figure.SeriesBuilder("non-AMB test MSE" + suffix, true, Figure.Style.LINE);
            Figure.SeriesBuilder a11 = new Figure.SeriesBuilder("AMB test MSE" + suffix, true, Figure.Style.LINE);
            Figure.SeriesBuilder n11 = new Figure.SeriesBuilder("non-AMB test MSE" + suffix, true, Figure.Style.LINE);
            for (Row r : g.getValue()) {
                String label = Figure.degrees(r.radius());
                double d = r.difference().mean();
                a9.add(point(d, r.ambMse(), label));
                n9.add(point(d, r.nonMse(), label));
                for (int i = 0; i < 3; i++) {
                    angles.get(i).add(r.radius(), r.angle(i), "");
                    changes.get(i).add(r.radius(), r.change(i), "");
                }
                a10.add(r.radius(), r.ambMse(), "");
                n10.add(r.radius(), r.nonMse(), "");
                a11.add(r.radius(), r.ambMse(), "");
                n11.add(r.radius(), r.nonMse(), "");
                counts.add(r.pairs().size());
                counts.add(r.ambMse().n());
                counts.add(r.nonMse().n());
            }
            f9.add(a9.build());
            f9.add(n9.build());
            angles.forEach(b -> f10.add(b.build()));
            f10.add(a10.build());
            f10.add(n10.build());
            changes.forEach(b -> f11.add(b.build()));
            f11.add(a11.build());
            f11.add(n11.build());
        }
        String n = " Means over " + ReportBuilder.repeats(counts) + " per point (the table gives each point's"
                + " count); error bars are one sample standard deviation over the repeats (none for one). Centred"
                + " PCA (sample covariance) of the training inputs, regenerated from each run's configuration."
                + " AMB: `as-sampled`; non-AMB: `canonical`. The paper's values are not drawn: its figures' data"
                + " is not in its text.";
        Figure fig9 = new Figure("fig9", "Fig. 9: test MSE of AMB and non-AMB against the PC-matrix difference",
                "The paper's Fig. 9 from evojoint's runs: x the length (Frobenius norm) of the difference between"
                        + " the AMB and the non-AMB 4x4 principal-component matrices of one repeat's training"
                        + " inputs, eigenvectors sign-aligned (each non-AMB component negated where its dot product"
                        + " with the AMB one is negative), the mean over the repeats; y (log) the test MSE of the"
                        + " AMB and of the non-AMB runs; points labelled with their radius, joined in order of"
                        + " it." + n,
                Figure.Axis.linear("PC-matrix difference (Frobenius norm, centred PCA)"), Figure.Axis.log("test MSE"),
                null, f9, List.of());
        Figure fig10 = new Figure("fig10", "Fig. 10: change of orientation of the principal components, AMB"
                + " against non-AMB, and test MSE, against the radius",
                "The paper's Fig. 10 from evojoint's runs: x the cone radius in degrees; left axis the rotation"
                        + " angle `2 acos |<a_i, b_i>|` in degrees between corresponding principal components PC1"
                        + " to PC3 of the AMB and the non-AMB training inputs of one repeat; right axis (log) the"
                        + " test MSE of the AMB and the non-AMB runs." + n,
                Figure.Axis.linear("cone radius (degrees)"), Figure.Axis.linear("angle between components (degrees)"),
                Figure.Axis.log("test MSE"), f10, List.of());
        Figure fig11 = new Figure("fig11", "Fig. 11: change of the principal components' contributions, AMB"
                + " against non-AMB, and test MSE, against the radius",
                "The paper's Fig. 11 from evojoint's runs: x the cone radius in degrees; left axis each principal"
                        + " component's contribution (its eigenvalue's share of their sum) in the AMB minus that"
                        + " in the non-AMB training inputs of one repeat, in percentage points, PC1 to PC3; right"
                        + " axis (log) the test MSE of the AMB and the non-AMB runs." + n,
                Figure.Axis.linear("cone radius (degrees)"),
                Figure.Axis.linear("contribution change, AMB - non-AMB (percentage points)"),
                Figure.Axis.log("test MSE"), f11, List.of());
        return List.of(fig9, fig10, fig11);
    }

    private static Figure.Point point(double x, Stats y, String label) {
        return new Figure.Point(x, y.mean(), y.n() > 1 ? y.sd() : Double.NaN, label);
    }
}
