package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.dataset.PatternSet;
import org.evojoint.evolution.RunControl;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.sweep.Shard;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepListener;
import org.evojoint.sweep.SweepReader;
import org.evojoint.sweep.SweepRun;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The report's figures against hand computations: two tiny sweeps run once (samples/sweeps/tiny-report.json over
 * the radius and the hemisphere mode, and one over the limb axis), reported, and every figure checked against
 * what the cells' summary.json files and a PCA computed directly give.
 */
class ReportBuilderTest {

    @TempDir
    static Path tmp;
    static Path amb, axis;
    static SweepResults ambResults, axisResults;
    static Report ambReport, axisReport;

    static final String AXIS_SWEEP = """
            {"format": "evojoint-sweep", "version": 1, "name": "axis",
             "base": {"constraint": {"type": "cone", "radiusDeg": 30},
                      "dataset": {"train": 50, "validation": 20, "test": 30},
                      "evolution": {"population": 4, "generations": 2, "maxHidden": 3},
                      "training": {"maxEpochs": 8}},
             "vary": [{"key": "limb.axis", "values": ["Y", "X"]}],
             "repeats": 2, "seed": 2}
            """;

    @BeforeAll
    static void runSweeps() throws Exception {
        amb = tmp.resolve("amb");
        axis = tmp.resolve("axis");
        SweepRun.run(Sweep.of(SweepReader.read(Samples.file("sweeps/tiny-report.json"))), amb, Shard.ALL, 1, false,
                SweepListener.NONE, new RunControl());
        SweepRun.run(Sweep.of(SweepReader.parse(AXIS_SWEEP, null)), axis, Shard.ALL, 1, false, SweepListener.NONE,
                new RunControl());
        ambResults = SweepResults.read(amb);
        axisResults = SweepResults.read(axis);
        ambReport = ReportBuilder.build(ambResults, Integer.MAX_VALUE);
        axisReport = ReportBuilder.build(axisResults, 1);
    }

    static Table table(Report r, String id) {
        return r.tables().stream().filter(t -> t.id().equals(id)).findFirst().orElseThrow();
    }

    static Figure figure(Report r, String id) {
        return r.figures().stream().filter(f -> f.id().equals(id)).findFirst().orElseThrow();
    }

    static double number(Table t, int row, String column) {
        return ((Table.Number) t.rows().get(row).get(t.columns().indexOf(column))).value();
    }

    static String text(Table t, int row, String column) {
        return t.rows().get(row).get(t.columns().indexOf(column)).csv();
    }

    /** {@code metrics.test.mse} and the like of a cell's summary.json, read independently of the report. */
    static JsonNode summary(Path sweep, String id) {
        return Json.readTree(sweep.resolve("cells").resolve(id).resolve("summary.json"));
    }

    @Test
    void theReportShowsWhatTheSweepVaries() {
        assertThat(ambReport.tables()).extracting(Table::id).containsExactly("cells", "table3", "amb");
        assertThat(ambReport.figures()).extracting(Figure::id).containsExactly("fig3", "fig4", "fig9", "fig10",
                "fig11", "fig5-0000", "fig5-0002", "fig5-0004", "fig5-0006");
        assertThat(axisReport.tables()).extracting(Table::id).containsExactly("cells", "table3", "table2");
        assertThat(axisReport.figures()).extracting(Figure::id).containsExactly("fig5-0000");
        assertThat(ambReport.completeCells()).isEqualTo(8);
        assertThat(ambReport.totalCells()).isEqualTo(8);
        assertThat(ambReport.introduction()).contains("**Cells reported: 8 of 8 complete** (4 of 4 combinations");
    }

    @Test
    void tableThreeIsTheStatisticsOfTheSummariesWithThePapersRow() {
        Table t = table(ambReport, "table3");
        // combination 3: radius 120, canonical; cells 0006 and 0007
        double a = summary(amb, "0006").path("metrics").path("test").path("mse").asDouble();
        double b = summary(amb, "0007").path("metrics").path("test").path("mse").asDouble();
        double mean = (a + b) / 2, sd = Math.abs(a - b) / Math.sqrt(2);
        assertThat(text(t, 3, "constraint.radiusDeg")).isEqualTo("120");
        assertThat(text(t, 3, "dataset.hemisphere")).isEqualTo("\"canonical\"");
        assertThat(number(t, 3, "runs")).isEqualTo(2);
        assertThat(number(t, 3, "test MSE mean")).isCloseTo(mean, within(1e-18));
        assertThat(number(t, 3, "test MSE sd")).isCloseTo(sd, within(1e-15));
        assertThat(number(t, 3, "test MSE min")).isEqualTo(Math.min(a, b));
        assertThat(number(t, 3, "test MSE max")).isEqualTo(Math.max(a, b));
        double h0 = summary(amb, "0006").path("network").path("hidden").asDouble();
        double h1 = summary(amb, "0007").path("network").path("hidden").asDouble();
        assertThat(number(t, 3, "hidden nodes mean")).isEqualTo((h0 + h1) / 2);
        double d0 = summary(amb, "0006").path("metrics").path("test").path("meanDistance4d").asDouble();
        double d1 = summary(amb, "0007").path("metrics").path("test").path("meanDistance4d").asDouble();
        assertThat(number(t, 3, "4-D distance mean")).isCloseTo((d0 + d1) / 2, within(1e-15));
        // every combination is a cone: the paper's regular row once, after the last
        assertThat(t.rows()).hasSize(5);
        assertThat(text(t, 4, "source")).isEqualTo("paper, Table III regular");
        assertThat(text(t, 4, "test MSE min")).isEqualTo("4.79E-05");
        assertThat(text(t, 4, "test MSE mean")).isEqualTo("3.31E-04");
        assertThat(text(t, 4, "hidden nodes mean")).isEqualTo("16");
        assertThat(text(t, 4, "endpoint error mean")).isEqualTo("0.0197");
        assertThat(text(t, 4, "4-D distance mean")).isEqualTo(PaperValues.NOT_GIVEN);
    }

    @Test
    void theCellTableHasEveryCompleteCell() {
        Table t = table(ambReport, "cells");
        assertThat(t.rows()).hasSize(8);
        JsonNode s = summary(amb, "0005");
        assertThat(text(t, 5, "id")).isEqualTo("0005");
        assertThat(number(t, 5, "test MSE")).isEqualTo(s.path("metrics").path("test").path("mse").asDouble());
        assertThat(number(t, 5, "links")).isEqualTo(s.path("network").path("links").asDouble());
        assertThat(number(t, 5, "endpoint error (raw)"))
                .isEqualTo(s.path("metrics").path("test").path("meanPythagoreanRaw").asDouble());
        assertThat(number(t, 5, "validity accuracy"))
                .isEqualTo(s.path("metrics").path("test").path("confusion").path("accuracy").asDouble());
        assertThat(text(t, 5, "evolution seed")).isEqualTo(s.path("evolutionSeed").asText());
    }

    @Test
    void figureThreeIsMeanAndSdPerRadiusPerHemisphereMode() {
        Figure f = figure(ambReport, "fig3");
        assertThat(f.series()).extracting(Figure.Series::name).containsExactly(
                "test MSE, dataset.hemisphere=\"as-sampled\"", "hidden nodes, dataset.hemisphere=\"as-sampled\"",
                "test MSE, dataset.hemisphere=\"canonical\"", "hidden nodes, dataset.hemisphere=\"canonical\"");
        assertThat(f.y().log()).isTrue();
        assertThat(f.y2()).isNotNull();
        Figure.Point p = f.series().get(0).points().get(1); // as-sampled, 120 degrees: cells 0004, 0005
        double a = summary(amb, "0004").path("metrics").path("test").path("mse").asDouble();
        double b = summary(amb, "0005").path("metrics").path("test").path("mse").asDouble();
        assertThat(p.x()).isEqualTo(120);
        assertThat(p.y()).isCloseTo((a + b) / 2, within(1e-18));
        assertThat(p.yError()).isCloseTo(Math.abs(a - b) / Math.sqrt(2), within(1e-15));
        assertThat(f.caption()).contains("(2 repeats per point)");
    }

    @Test
    void figureFourIsTheFirstComponentsAngleOfTheCentredTrainingPca() {
        Figure f = figure(ambReport, "fig4");
        assertThat(f.series()).hasSize(2);
        double sum = 0;
        for (String id : List.of("0004", "0005")) {
            CellResult c = cell(ambResults, id);
            sum += Pca.of(CellDatasets.generate(c).train(), PcaConvention.CENTRED).angleToIdentityDeg(0);
        }
        Figure.Point p = f.series().get(0).points().get(1);
        assertThat(p.x()).isCloseTo(sum / 2, within(1e-12));
        assertThat(p.label()).isEqualTo("120°");
    }

    @Test
    void theAmbiguityTableIsThePcaOfTheSameDrawsMappedOrNot() {
        Table t = table(ambReport, "amb");
        assertThat(t.rows()).hasSize(2);
        // below 90 degrees nothing is mapped and the PCAs are identical
        assertThat(number(t, 0, "radius")).isEqualTo(60);
        assertThat(number(t, 0, "mapped share (AMB, w < 0)")).isZero();
        assertThat(number(t, 0, "PC-matrix difference mean")).isZero();
        assertThat(number(t, 0, "PC1 angle mean")).isZero();
        // at 120 degrees: repeat r's AMB cell and non-AMB cell, compared directly
        double difference = 0, mapped = 0, angle2 = 0;
        for (String[] pair : List.of(new String[] {"0004", "0006"}, new String[] {"0005", "0007"})) {
            PatternSet a = CellDatasets.generate(cell(ambResults, pair[0])).train();
            PatternSet n = CellDatasets.generate(cell(ambResults, pair[1])).train();
            assertThat(cell(ambResults, pair[0]).config().dataset().hemisphere()).isEqualTo(HemisphereMode.AS_SAMPLED);
            Pca pa = Pca.of(a), pn = Pca.of(n);
            difference += frobenius(pa, pn) / 2;
            int negative = 0;
            for (int i = 0; i < a.size(); i++) {
                negative += a.input(i).w() < 0 ? 1 : 0;
                // the same draws: the non-AMB input is the AMB input mapped to w >= 0
                assertThat(n.input(i)).isEqualTo(a.input(i).w() < 0 ? a.input(i).negate() : a.input(i));
            }
            mapped += negative / (double) a.size() / 2;
            double dot = 0;
            for (int k = 0; k < 4; k++) {
                dot += pa.eigenvectors()[1][k] * pn.eigenvectors()[1][k];
            }
            angle2 += Math.toDegrees(2 * Math.acos(Math.min(1, Math.abs(dot)))) / 2;
        }
        assertThat(number(t, 1, "radius")).isEqualTo(120);
        assertThat(number(t, 1, "pairs")).isEqualTo(2);
        assertThat(mapped).isGreaterThan(0);
        assertThat(number(t, 1, "mapped share (AMB, w < 0)")).isCloseTo(mapped, within(1e-15));
        assertThat(number(t, 1, "PC-matrix difference mean")).isCloseTo(difference, within(1e-12));
        assertThat(number(t, 1, "PC2 angle mean")).isCloseTo(angle2, within(1e-6));
        assertThat(difference).isGreaterThan(0);
        Figure f9 = figure(ambReport, "fig9");
        assertThat(f9.series()).extracting(Figure.Series::name).containsExactly("AMB test MSE", "non-AMB test MSE");
        assertThat(f9.series().get(0).points().get(1).x()).isCloseTo(difference, within(1e-12));
        assertThat(f9.series().get(1).points().get(1).label()).isEqualTo("120°");
        assertThat(figure(ambReport, "fig10").series()).hasSize(5).filteredOn(Figure.Series::secondAxis).hasSize(2);
        assertThat(figure(ambReport, "fig11").series()).extracting(Figure.Series::name).startsWith(
                "PC1 contribution change", "PC2 contribution change", "PC3 contribution change");
    }

    /** The Frobenius norm of the difference of the principal-component matrices, rows sign-aligned. */
    static double frobenius(Pca a, Pca b) {
        double s = 0;
        for (int i = 0; i < 4; i++) {
            double dot = 0;
            for (int k = 0; k < 4; k++) {
                dot += a.eigenvectors()[i][k] * b.eigenvectors()[i][k];
            }
            for (int k = 0; k < 4; k++) {
                double d = a.eigenvectors()[i][k] - Math.signum(dot == 0 ? 1 : dot) * b.eigenvectors()[i][k];
                s += d * d;
            }
        }
        return Math.sqrt(s);
    }

    @Test
    void tableTwoIsTheUncentredPopulationVarianceBesideThePapersRows() {
        Table t = table(axisReport, "table2");
        assertThat(t.rows()).extracting(r -> r.get(0).csv() + " " + r.get(1).csv()).containsExactly(
                "evojoint \"Y\"", "paper, Table II Y", "evojoint \"X\"", "paper, Table II X");
        double unc = 0, cen = 0;
        for (String id : List.of("0002", "0003")) { // limb along X
            PatternSet train = CellDatasets.generate(cell(axisResults, id)).train();
            unc += Pca.of(train, PcaConvention.UNCENTRED).contributionPopulationVariance() / 2;
            cen += Pca.of(train, PcaConvention.CENTRED).contributionVariance() / 2;
        }
        assertThat(number(t, 2, "contribution variance (uncentred, population) mean")).isCloseTo(unc, within(1e-9));
        assertThat(number(t, 2, "contribution variance (centred, sample) mean")).isCloseTo(cen, within(1e-9));
        assertThat(text(t, 3, "contribution variance (uncentred, population) mean")).isEqualTo("317.2301");
        assertThat(text(t, 3, "test MSE mean")).isEqualTo("4.88E-04");
        assertThat(text(t, 3, "endpoint error mean")).isEqualTo("0.0257511");
        double a = summary(axis, "0002").path("metrics").path("test").path("meanPythagorean").asDouble();
        double b = summary(axis, "0003").path("metrics").path("test").path("meanPythagorean").asDouble();
        assertThat(number(t, 2, "endpoint error mean")).isCloseTo((a + b) / 2, within(1e-15));
    }

    @Test
    void figureFiveIsTheEvaluatorsPerPatternErrorWhoseMeanIsTheSummarys() {
        for (String id : List.of("0000", "0006")) {
            CellResult c = cell(ambResults, id);
            PatternErrors e = PatternErrors.of(NetFile.read(c.dir().resolve("best-net.json")),
                    CellDatasets.generate(c).test(), c.config().constraint().center());
            JsonNode test = summary(amb, id).path("metrics").path("test");
            double d4 = 0, py = 0;
            for (int i = 0; i < e.size(); i++) {
                d4 += e.distance4d()[i];
                py += e.endpoint()[i];
            }
            assertThat(d4 / e.size()).isEqualTo(test.path("meanDistance4d").asDouble());
            assertThat(py / e.size()).isEqualTo(test.path("meanPythagorean").asDouble());
            assertThat(e.overall().mse()).isEqualTo(test.path("mse").asDouble());
            for (int i = 0; i < e.size(); i++) {
                assertThat(e.angleDeg()[i]).isBetween(0.0, 180.0);
                // the paper sampler swings up to twice the radius, so the angle to the centre is at most that
                assertThat(e.angleDeg()[i]).isLessThanOrEqualTo(2 * c.radiusDeg() + 1e-9);
                assertThat(e.valid()[i]).isEqualTo(e.angleDeg()[i] <= c.radiusDeg() + 1e-9);
            }
        }
        Figure f = figure(ambReport, "fig5-0006");
        assertThat(f.series()).extracting(Figure.Series::name).containsExactly("4-D distance, valid",
                "4-D distance, invalid", "endpoint error, valid", "endpoint error, invalid");
        assertThat(f.series().get(0).points().size() + f.series().get(1).points().size()).isEqualTo(40);
        assertThat(f.markers()).containsExactly(new Figure.Marker(120, "boundary (120°)"));
    }

    @Test
    void regeneratedDatasetsEqualTheCellsFilesAndAChangedFileIsRefused() throws IOException {
        for (CellResult c : ambResults.cells()) {
            assertThat(CellDatasets.sameSplits(CellDatasets.generate(c), DatasetCsv.read(c.dir().resolve("dataset.csv"))))
                    .as(c.id()).isTrue();
        }
        Path copy = copy(axis, tmp.resolve("changed"), p -> true);
        Path file = copy.resolve("cells/0001/dataset.csv");
        List<String> lines = new ArrayList<>(Files.readAllLines(file));
        String[] f = lines.get(1).split(",");
        f[1] = Double.toString(Double.parseDouble(f[1]) + 1e-9);
        lines.set(1, String.join(",", f));
        Files.write(file, lines);
        assertThatThrownBy(() -> ReportBuilder.build(SweepResults.read(copy), 0))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ": is not the dataset its config.json generates; the report regenerates datasets"
                        + " from the configuration and would describe other data");
    }

    @Test
    void onlyCompleteCellsAreReportedAndNoneIsRefused() throws IOException {
        Path partial = copy(amb, tmp.resolve("partial"), p -> !p.endsWith("cells/0003/summary.json"));
        SweepResults r = SweepResults.read(partial);
        assertThat(r.cells()).extracting(CellResult::id).containsExactly("0000", "0001", "0002", "0004", "0005",
                "0006", "0007");
        Report report = ReportBuilder.build(r, 0);
        assertThat(report.introduction()).contains("**Cells reported: 7 of 8 complete**")
                .contains("still running or partly sharded");
        assertThat(number(table(report, "table3"), 1, "runs")).isEqualTo(1);
        assertThat(figure(report, "fig3").caption()).contains("(1 to 2 repeats per point)");
        Path none = copy(amb, tmp.resolve("none"), p -> !p.getFileName().toString().equals("summary.json"));
        assertThatThrownBy(() -> ReportBuilder.build(SweepResults.read(none), 0))
                .isInstanceOf(ReportBuilder.NoCompleteCellException.class)
                .hasMessage(none + ": no complete cell yet (0 of 8 cells); nothing to report");
    }

    @Test
    void whatIsNoSweepIsRefusedInOneLine() throws IOException {
        Path missing = tmp.resolve("missing");
        assertThatThrownBy(() -> SweepResults.read(missing)).hasMessage(missing + ": does not exist");
        Path empty = Files.createDirectories(tmp.resolve("empty"));
        assertThatThrownBy(() -> SweepResults.read(empty))
                .hasMessage(empty + ": is not a sweep directory (it has no sweep.json)");
        Path bad = copy(axis, tmp.resolve("bad"), p -> true);
        Files.writeString(bad.resolve("cells/0002/summary.json"), "{\"generations\": ");
        assertThatThrownBy(() -> SweepResults.read(bad)).isInstanceOf(InputFileException.class)
                .hasMessageStartingWith(bad.resolve("cells/0002/summary.json") + ": ");
    }

    @Test
    void statisticsAndNumbers() {
        Stats s = Stats.of(1, 2, 3, 4);
        assertThat(s).isEqualTo(new Stats(4, 2.5, Math.sqrt(5.0 / 3), 1, 4));
        assertThat(Stats.of(7).sd()).isZero();
        assertThat(Table.format(2.4312e-4, 3)).isEqualTo("2.43e-4");
        assertThat(Table.format(2.5004e-4, 3)).isEqualTo("2.5e-4");
        assertThat(Table.format(-0.0200001, 3)).isEqualTo("-0.02");
        assertThat(Table.format(0.038812, 3)).isEqualTo("0.0388");
        assertThat(Table.format(19, 3)).isEqualTo("19");
        assertThat(Table.format(312.456, 4)).isEqualTo("312.5");
        assertThat(Table.format(Double.NaN, 3)).isEmpty();
        Table t = new Table("t", "T", "", List.of("a", "b"), List.of(List.of(Table.text("x, \"y\""),
                Table.number(0.1 + 0.2))));
        assertThat(t.toCsv()).isEqualTo("a,b\n\"x, \"\"y\"\"\",0.30000000000000004\n");
        assertThat(t.toMarkdown()).isEqualTo("| a | b |\n|---|---|\n| x, \"y\" | 0.3 |\n");
    }

    static CellResult cell(SweepResults r, String id) {
        return r.cells().stream().filter(c -> c.id().equals(id)).findFirst().orElseThrow();
    }

    /** A copy of the directory {@code from} with the files {@code keep} accepts (relative paths). */
    static Path copy(Path from, Path to, java.util.function.Predicate<Path> keep) throws IOException {
        try (Stream<Path> s = Files.walk(from)) {
            for (Path p : (Iterable<Path>) s.sorted(Comparator.naturalOrder())::iterator) {
                Path rel = from.relativize(p), dest = to.resolve(rel.toString());
                if (Files.isDirectory(p)) {
                    Files.createDirectories(dest);
                } else if (keep.test(rel)) {
                    Files.copy(p, dest);
                }
            }
        }
        return to;
    }
}
