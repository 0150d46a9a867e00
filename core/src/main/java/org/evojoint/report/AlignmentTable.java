package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.PcaConvention;
import org.evojoint.report.SweepResults.Combination;

/**
 * Table II: per limb alignment, the variance of the eigenvector contributions of the training inputs (the
 * uncentred second-moment PCA with the population variance of the four percentage contributions, the convention
 * that gives Table II's magnitude, docs/paper-datasets.md; beside it the centred PCA's sample variance), the test
 * MSE, endpoint error and 4-D distance, each the mean over the repeats with its sample standard deviation, and
 * after each alignment the paper's Table II row for it.
 */
final class AlignmentTable {

    private AlignmentTable() {
    }

    static Table of(SweepResults s, List<Combination> combos, CellDatasets data) {
        int axisKey = s.keys().indexOf(ReportBuilder.AXIS);
        // the other values, as the report shows them: a labelled entry's label even if it holds the axis
        int axisColumn = s.columns().indexOf(ReportBuilder.AXIS);
        List<String> cols = new ArrayList<>(List.of("source", "alignment"));
        List<String> rest = new ArrayList<>(s.columns());
        if (axisColumn >= 0) {
            rest.remove(axisColumn);
        }
        cols.addAll(rest);
        cols.addAll(List.of("runs", "contribution variance (uncentred, population) mean", "sd",
                "contribution variance (centred, sample) mean", "sd", "test MSE mean", "sd", "endpoint error mean",
                "sd", "4-D distance mean", "sd"));
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (Combination c : combos) {
            List<CellResult> cells = c.cells();
            JsonNode axis = cells.get(0).values().get(axisKey);
            List<Table.Cell> r = new ArrayList<>(List.of(Table.text("evojoint"), Table.text(axis.toString())));
            List<String> shown = s.shown(cells.get(0));
            for (int k = 0; k < shown.size(); k++) {
                if (k != axisColumn) {
                    r.add(Table.text(shown.get(k)));
                }
            }
            r.add(Table.number(cells.size()));
            add(r, Stats.of(cells, x -> data.trainingPca(x, PcaConvention.UNCENTRED).contributionPopulationVariance()));
            add(r, Stats.of(cells, x -> data.trainingPca(x, PcaConvention.CENTRED).contributionVariance()));
            add(r, Stats.of(cells, x -> x.summary().testMse()));
            add(r, Stats.of(cells, x -> x.summary().testEndpoint()));
            add(r, Stats.of(cells, x -> x.summary().testDistance4d()));
            rows.add(r);
            if (axis.isTextual()) {
                PaperValues.tableTwo(axis.asText()).ifPresent(p -> {
                    List<Table.Cell> pr = new ArrayList<>(List.of(Table.text("paper, Table II"),
                            Table.text(p.alignment())));
                    rest.forEach(k -> pr.add(Table.text("")));
                    String ng = PaperValues.NOT_GIVEN;
                    for (String v : List.of("5", p.variance(), ng, ng, ng, p.avgMse(), ng, p.avgPythag(), ng, ng,
                            ng)) {
                        pr.add(Table.text(v));
                    }
                    rows.add(pr);
                });
            }
        }
        return new Table("table2", "Table II: limb alignment", "Per alignment (`limb.axis`): the variance of the"
                + " eigenvector contributions of each run's training inputs (regenerated from its configuration),"
                + " under the uncentred second-moment PCA with the population variance of the four percentage"
                + " contributions (the convention that gives Table II's magnitude, docs/paper-datasets.md), and"
                + " under the centred PCA with the sample variance; the test MSE, endpoint error and 4-D distance of"
                + " the best network. Each is the mean over the runs with its sample standard deviation. The paper's"
                + " Table II row for the alignment follows, as printed; the paper does not say which PCA convention,"
                + " radius or dataset sizes it used, and gives its \"Average Pythagorean Error\", shown as the"
                + " endpoint error.", cols, rows);
    }

    private static void add(List<Table.Cell> r, Stats st) {
        r.add(Table.number(st.mean(), 4));
        r.add(Table.number(st.sd(), 3));
    }
}
