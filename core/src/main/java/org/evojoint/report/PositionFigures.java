package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.netfile.NetFile;
import org.evojoint.report.SweepResults.Combination;

/**
 * Fig. 5, error against position: for the first complete repeat of each given combination, its best network
 * ({@code best-net.json}) evaluated on its test split (regenerated from its configuration), each pattern's 4-D
 * distance and endpoint error against the angle between the limb's direction under the input orientation and the
 * constraint's centre; valid and invalid patterns as separate series; for a cone, a marker at its radius.
 */
final class PositionFigures {

    private PositionFigures() {
    }

    static List<Figure> of(SweepResults s, List<Combination> combos, CellDatasets data) {
        List<Figure> out = new ArrayList<>();
        for (Combination c : combos) {
            CellResult cell = c.first();
            NetFile net = NetFile.read(cell.dir().resolve(EvolutionRun.BEST_NET));
            PatternErrors e = PatternErrors.of(net, data.dataset(cell).test(), cell.config().constraint().center());
            out.add(figure(s, c, cell, e));
        }
        return out;
    }

    private static Figure figure(SweepResults s, Combination c, CellResult cell, PatternErrors e) {
        List<Figure.Series> series = new ArrayList<>();
        double[] angle = e.angleDeg(), d4 = e.distance4d(), py = e.endpoint();
        boolean[] valid = e.valid();
        for (int metric = 0; metric < 2; metric++) {
            for (boolean v : new boolean[] {true, false}) {
                Figure.SeriesBuilder b = new Figure.SeriesBuilder((metric == 0 ? "4-D distance" : "endpoint error")
                        + (v ? ", valid" : ", invalid"), false, Figure.Style.SCATTER);
                double[] y = metric == 0 ? d4 : py;
                for (int i = 0; i < e.size(); i++) {
                    if (valid[i] == v) {
                        b.add(Figure.Point.of(angle[i], y[i]));
                    }
                }
                series.add(b.build());
            }
        }
        List<Figure.Marker> markers = new ArrayList<>();
        String boundary = "";
        if (cell.config().constraint() instanceof ConstraintConfig.Cone cone) {
            markers.add(new Figure.Marker(cone.radiusDeg(), "boundary (" + Figure.degrees(cone.radiusDeg()) + ")"));
            boundary = " The vertical line marks the cone's boundary, its radius.";
        }
        String values = s.label(c);
        return new Figure("fig5-" + cell.id(), "Fig. 5: error against position, cell " + cell.id()
                + (s.keys().isEmpty() ? "" : " (" + values + ")"),
                String.format(Locale.ROOT, "The paper's Fig. 5 from evojoint's run %s (repeat %d, the first complete"
                        + " repeat of its combination%s): its best network evaluated on its %d test patterns"
                        + " (regenerated from its configuration) by the project's evaluator, as `eval` does. x the"
                        + " angle in degrees between the limb's direction under the input orientation, `q a q*`, and"
                        + " the constraint's centre; y each pattern's 4-D distance between the ideal and the"
                        + " network's (normalised) quaternion (the paper's Fig. 5 caption) and its endpoint error"
                        + " (section 3.1's Pythagorean error); valid and invalid patterns apart. One run, no error"
                        + " bars: means %s (4-D) and %s (endpoint), %d invalid patterns.%s The paper's points are"
                        + " not drawn: its figure's data is not in its text.",
                        cell.id(), cell.repeat(), s.keys().isEmpty() ? "" : ", " + values, e.size(),
                        Table.format(e.overall().meanDistance4d(), 4), Table.format(e.overall().meanPythagorean(), 4),
                        e.overall().confusion().truePositive() + e.overall().confusion().falseNegative(), boundary),
                Figure.Axis.linear("angle between limb and constraint centre (degrees)"),
                Figure.Axis.linear("error per pattern (4-D distance, endpoint distance)"), null, series, markers);
    }
}
