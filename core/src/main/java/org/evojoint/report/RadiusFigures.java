package org.evojoint.report;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.evojoint.dataset.PcaConvention;
import org.evojoint.report.SweepResults.Combination;

/**
 * Figs. 3 and 4 of a sweep over the cone radius: one series per combination of the other varied values (per
 * hemisphere mode when the sweep varies it), points in order of the radius, each the mean over the combination's
 * complete runs with the sample standard deviation as error bar.
 * <ul>
 *   <li>Fig. 3: x the radius in degrees; the test MSE (log axis) and, on the second axis, the hidden nodes.</li>
 *   <li>Fig. 4: x the change of orientation of the first principal component, the rotation angle between it and
 *       the identity quaternion ({@link org.evojoint.dataset.Pca#angleToIdentityDeg}), of the centred PCA of the
 *       training inputs, the mean over the runs; y the test MSE (log axis); points labelled with the radius.</li>
 * </ul>
 */
final class RadiusFigures {

    private RadiusFigures() {
    }

    static List<Figure> of(SweepResults s, List<Combination> combos, CellDatasets data) {
        Map<String, List<Combination>> groups = groups(s, combos, List.of(ReportBuilder.RADIUS));
        List<Figure.Series> fig3 = new ArrayList<>(), fig4 = new ArrayList<>();
        List<Integer> counts = new ArrayList<>();
        for (Map.Entry<String, List<Combination>> g : groups.entrySet()) {
            String suffix = g.getKey().isEmpty() ? "" : ", " + g.getKey();
            Figure.SeriesBuilder mse = new Figure.SeriesBuilder("test MSE" + suffix, false, Figure.Style.LINE);
            Figure.SeriesBuilder hidden = new Figure.SeriesBuilder("hidden nodes" + suffix, true, Figure.Style.LINE);
            Figure.SeriesBuilder orient = new Figure.SeriesBuilder("test MSE" + suffix, false, Figure.Style.LINE);
            for (Combination c : g.getValue()) {
                double r = c.first().radiusDeg();
                Stats m = Stats.of(c.cells(), x -> x.summary().testMse());
                counts.add(c.cells().size());
                mse.add(r, m, "");
                hidden.add(r, Stats.of(c.cells(), x -> x.summary().hidden()), "");
                Stats angle = Stats.of(c.cells(),
                        x -> data.trainingPca(x, PcaConvention.CENTRED).angleToIdentityDeg(0));
                orient.add(new Figure.Point(angle.mean(), m.mean(), m.n() > 1 ? m.sd() : Double.NaN,
                        Figure.degrees(r)));
            }
            fig3.add(mse.build());
            fig3.add(hidden.build());
            fig4.add(orient.build());
        }
        String n = ReportBuilder.repeats(counts);
        String bars = " Each point is the mean over the complete runs of its combination (" + n + " per point);"
                + " error bars are one sample standard deviation over those runs (none for a single run).";
        Figure f3 = new Figure("fig3", "Fig. 3: test MSE and hidden nodes against the cone radius",
                "The paper's Fig. 3 (MSE and hidden nodes against the constraint range) from evojoint's runs: x the"
                        + " cone radius in degrees; left axis (log) the best network's test MSE, right axis its"
                        + " hidden nodes." + bars + " One line pair per combination of the other varied values."
                        + " The paper's values are not drawn: its figure's data is not in its text.",
                Figure.Axis.linear("cone radius (degrees)"), Figure.Axis.log("test MSE"),
                Figure.Axis.linear("hidden nodes"), fig3, List.of());
        Figure f4 = new Figure("fig4", "Fig. 4: test MSE against the change of orientation of the first principal"
                + " component",
                "The paper's Fig. 4 from evojoint's runs: x the rotation angle in degrees between the first principal"
                        + " component, read as a unit quaternion, and the identity (`2 acos |e1.w|`), of the"
                        + " centred PCA (sample covariance) of each run's training inputs, regenerated from its"
                        + " configuration, the mean over the runs; y (log) the test MSE." + bars + " Points are"
                        + " labelled with their radius and joined in order of it. The paper's values are not"
                        + " drawn: its figure's data is not in its text.",
                Figure.Axis.linear("first principal component to identity (degrees, centred PCA)"),
                Figure.Axis.log("test MSE"), null, fig4, List.of());
        return List.of(f3, f4);
    }

    /**
     * The combinations grouped by their values at the varied keys outside {@code except} (labelled as
     * {@link ReportBuilder#restLabel} does; "" when there are none), each group in order of the radius.
     */
    static Map<String, List<Combination>> groups(SweepResults s, List<Combination> combos, List<String> except) {
        Map<String, List<Combination>> groups = new LinkedHashMap<>();
        for (Combination c : combos) {
            groups.computeIfAbsent(ReportBuilder.restLabel(s, c.first(), except), k -> new ArrayList<>()).add(c);
        }
        groups.values().forEach(l -> l.sort(Comparator.comparingDouble(c -> c.first().radiusDeg())));
        return groups;
    }
}
