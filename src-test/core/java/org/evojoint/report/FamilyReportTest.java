package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.evolution.RunControl;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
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
 * The family and ablation reports against hand computations from the cells' summary.json files, read here
 * independently of the report (through cells.json's labels and each cell's config.json): samples/sweeps/
 * tiny-family.json (three joints, two repeats), tiny-ablation.json (the same family with and without Lamarckian
 * inheritance) and a labelled constraint entry whose labels name the other kind.
 */
class FamilyReportTest {

    @TempDir
    static Path tmp;
    static Path family, ablation, misnamed;
    static Report familyReport, ablationReport, misnamedReport;

    /** Labels that say the opposite of the constraint: the kind must come from the constraint. */
    static final String MISNAMED = """
            {"format": "evojoint-sweep", "version": 1, "name": "misnamed",
             "base": {"dataset": {"train": 40, "validation": 20, "test": 20},
                      "evolution": {"population": 4, "generations": 1, "maxHidden": 2}, "training": {"maxEpochs": 5}},
             "vary": [{"key": "constraint", "name": "shape", "labels": ["polygon-A", "cone-B"],
                       "values": [{"type": "cone", "radiusDeg": 40},
                                  {"type": "polygon", "center": "Y", "vertices": [[0.5, 1, 0.5], [-0.5, 1, 0.5],
                                                                                  [-0.5, 1, -0.5], [0.5, 1, -0.5]]}]}],
             "repeats": 1, "seed": 4}
            """;

    @BeforeAll
    static void runSweeps() throws Exception {
        family = tmp.resolve("family");
        ablation = tmp.resolve("ablation");
        misnamed = tmp.resolve("misnamed");
        run(Sweep.of(SweepReader.read(Samples.file("sweeps/tiny-family.json"))), family);
        run(Sweep.of(SweepReader.read(Samples.file("sweeps/tiny-ablation.json"))), ablation);
        run(Sweep.of(SweepReader.parse(MISNAMED, null)), misnamed);
        familyReport = ReportBuilder.build(SweepResults.read(family), 0);
        ablationReport = ReportBuilder.build(SweepResults.read(ablation), 0);
        misnamedReport = ReportBuilder.build(SweepResults.read(misnamed), 0);
    }

    static void run(Sweep s, Path dir) throws Exception {
        SweepRun.run(s, dir, Shard.ALL, 1, false, SweepListener.NONE, new RunControl());
    }

    /** A cell as read by hand: its labels, repeat, dataset seed, constraint type and test figures. */
    record Cell(String id, Map<String, String> labels, int repeat, long datasetSeed, String type, double endpoint,
                double distance, double mse, double hidden, double links, double accuracy, double trainEndpoint) {
        double get(String measure) {
            return switch (measure) {
                case "endpoint error" -> endpoint;
                case "4-D distance" -> distance;
                case "test MSE" -> mse;
                case "hidden nodes" -> hidden;
                case "links" -> links;
                case "validity accuracy" -> accuracy;
                case "train endpoint error" -> trainEndpoint;
                default -> throw new IllegalArgumentException(measure);
            };
        }
    }

    static List<Cell> cells(Path sweep) {
        List<Cell> out = new ArrayList<>();
        for (JsonNode c : Json.readTree(sweep.resolve("cells.json")).get("cells")) {
            Path dir = sweep.resolve(c.get("dir").asText());
            JsonNode s = Json.readTree(dir.resolve("summary.json")), test = s.path("metrics").path("test");
            Map<String, String> labels = new LinkedHashMap<>();
            c.path("labels").fields().forEachRemaining(e -> labels.put(e.getKey(), e.getValue().asText()));
            out.add(new Cell(c.get("id").asText(), labels, c.get("repeat").asInt(), c.get("datasetSeed").asLong(),
                    Json.readTree(dir.resolve("config.json")).path("constraint").path("type").asText(),
                    test.path("meanPythagorean").asDouble(), test.path("meanDistance4d").asDouble(),
                    test.path("mse").asDouble(), s.path("network").path("hidden").asDouble(),
                    s.path("network").path("links").asDouble(), test.path("confusion").path("accuracy").asDouble(),
                    s.path("metrics").path("train").path("meanPythagorean").asDouble()));
        }
        return out;
    }

    /** The cells of one joint (and, when not null, one inheritance), in repeat order. */
    static List<Cell> of(List<Cell> cells, String joint, String inheritance) {
        return cells.stream().filter(c -> c.labels().get("joint").equals(joint)
                && (inheritance == null || c.labels().get("inheritance").equals(inheritance))).toList();
    }

    static double mean(List<Double> v) {
        return v.stream().mapToDouble(Double::doubleValue).sum() / v.size();
    }

    static double sd(List<Double> v) {
        double m = mean(v), ss = 0;
        for (double x : v) {
            ss += (x - m) * (x - m);
        }
        return v.size() < 2 ? 0 : Math.sqrt(ss / (v.size() - 1));
    }

    static List<Double> values(List<Cell> cells, String measure) {
        return cells.stream().map(c -> c.get(measure)).toList();
    }

    /** The row of {@code t} whose {@code column} holds {@code value} and every other given column its value. */
    static int row(Table t, String... columnsAndValues) {
        for (int r = 0; r < t.rows().size(); r++) {
            boolean all = true;
            for (int i = 0; i < columnsAndValues.length; i += 2) {
                all &= ReportBuilderTest.text(t, r, columnsAndValues[i]).equals(columnsAndValues[i + 1]);
            }
            if (all) {
                return r;
            }
        }
        throw new AssertionError("no row " + String.join(" ", columnsAndValues));
    }

    static List<String> joints(List<Cell> cells) {
        return cells.stream().map(c -> c.labels().get("joint")).distinct().toList();
    }

    @Test
    void aLabelledSweepGetsTheFamilyTableAndFigureAndAnAblationItsOwnToo() {
        assertThat(familyReport.tables()).extracting(Table::id).containsExactly("cells", "table3", "family",
                "valid-poses", "steep");
        assertThat(familyReport.figures()).extracting(Figure::id).containsExactly("fig-family");
        assertThat(ablationReport.tables()).extracting(Table::id).containsExactly("cells", "table3", "family",
                "valid-poses", "steep", "ablation", "ablation-joints");
        assertThat(ablationReport.figures()).extracting(Figure::id).containsExactly("fig-family", "fig-ablation",
                "fig-ablation-paired");
        assertThat(misnamedReport.tables()).extracting(Table::id).containsExactly("cells", "table3", "family",
                "valid-poses", "steep");
        assertThat(ablationReport.introduction()).contains("(labelled: `joint` for `limb`, `constraint`;"
                + " `inheritance` for `evolution.lamarckian`)");
    }

    @Test
    void labelsAreShownWhereverValuesAre() {
        List<Cell> cells = cells(ablation);
        Table t = ReportBuilderTest.table(ablationReport, "cells");
        assertThat(t.columns()).startsWith("id", "joint", "inheritance", "repeat");
        for (int r = 0; r < cells.size(); r++) {
            assertThat(ReportBuilderTest.text(t, r, "joint")).isEqualTo(cells.get(r).labels().get("joint"));
            assertThat(ReportBuilderTest.text(t, r, "inheritance")).isEqualTo(cells.get(r).labels().get("inheritance"));
        }
        assertThat(ReportBuilderTest.table(ablationReport, "table3").columns()).startsWith("source", "joint",
                "inheritance", "runs");
        assertThat(ReportBuilderTest.table(ablationReport, "table3").note()).contains("Labelled values are shown by"
                + " their labels: `joint` for `limb`, `constraint`");
    }

    @Test
    void theFamilyTableIsTheStatisticsOfEachJointsRepeats() {
        List<Cell> cells = cells(family);
        Table t = ReportBuilderTest.table(familyReport, "family");
        assertThat(t.columns()).startsWith("source", "joint", "kind", "runs", "test MSE mean", "test MSE sd",
                "test MSE sd over runs", "test MSE min", "test MSE max");
        List<String> joints = joints(cells);
        assertThat(joints).hasSize(3);
        for (int j = 0; j < joints.size(); j++) {
            List<Cell> runs = of(cells, joints.get(j), null);
            assertThat(runs).hasSize(2);
            assertThat(ReportBuilderTest.text(t, j, "joint")).isEqualTo(joints.get(j));
            assertThat(ReportBuilderTest.text(t, j, "kind")).isEqualTo(runs.get(0).type());
            assertThat(ReportBuilderTest.number(t, j, "runs")).isEqualTo(2);
            for (String m : List.of("test MSE", "hidden nodes", "links", "endpoint error", "4-D distance",
                    "validity accuracy", "train endpoint error")) {
                List<Double> v = values(runs, m);
                assertThat(ReportBuilderTest.number(t, j, m + " mean")).as(m).isCloseTo(mean(v), within(1e-15));
                assertThat(ReportBuilderTest.number(t, j, m + " sd")).as(m).isCloseTo(sd(v), within(1e-15));
                assertThat(ReportBuilderTest.number(t, j, m + " min")).as(m).isEqualTo(Math.min(v.get(0), v.get(1)));
                assertThat(ReportBuilderTest.number(t, j, m + " max")).as(m).isEqualTo(Math.max(v.get(0), v.get(1)));
                assertThat(t.rows().get(j).get(t.columns().indexOf(m + " sd over runs")).csv()).isEmpty();
            }
        }
    }

    @Test
    void theFamilyRowsAreTheMeanOverJointsOfTheirMeansWithBothSpreads() {
        List<Cell> cells = cells(family);
        Table t = ReportBuilderTest.table(familyReport, "family");
        for (String kind : List.of("cone", "polygon", "all")) {
            List<String> joints = joints(cells).stream().filter(j -> kind.equals("all")
                    || of(cells, j, null).get(0).type().equals(kind)).toList();
            int r = row(t, "kind", kind.equals("all") ? "all" : kind + "s");
            assertThat(ReportBuilderTest.text(t, r, "joint")).isEqualTo("mean over " + joints.size()
                    + (joints.size() == 1 ? " joint" : " joints"));
            assertThat(ReportBuilderTest.number(t, r, "runs")).isEqualTo(2 * joints.size());
            for (String m : List.of("endpoint error", "test MSE", "links", "train endpoint error")) {
                List<Double> means = joints.stream().map(j -> mean(values(of(cells, j, null), m))).toList();
                List<Double> all = joints.stream().flatMap(j -> values(of(cells, j, null), m).stream()).toList();
                assertThat(ReportBuilderTest.number(t, r, m + " mean")).as(kind + " " + m)
                        .isCloseTo(mean(means), within(1e-15));
                assertThat(ReportBuilderTest.number(t, r, m + " sd")).as(kind + " " + m)
                        .isCloseTo(sd(means), within(1e-15));
                assertThat(ReportBuilderTest.number(t, r, m + " sd over runs")).as(kind + " " + m)
                        .isCloseTo(sd(all), within(1e-15));
                assertThat(ReportBuilderTest.number(t, r, m + " min")).isEqualTo(all.stream().mapToDouble(x -> x)
                        .min().orElseThrow());
            }
        }
        // the paper's Table III rows and the targets, marked as such, at the end
        int regular = row(t, "source", "paper, Table III regular");
        assertThat(ReportBuilderTest.text(t, regular, "kind")).isEqualTo("cones");
        assertThat(ReportBuilderTest.text(t, regular, "endpoint error mean")).isEqualTo("0.0197");
        assertThat(ReportBuilderTest.text(t, regular, "test MSE min")).isEqualTo("4.79E-05");
        assertThat(ReportBuilderTest.text(t, regular, "links mean")).isEqualTo(PaperValues.NOT_GIVEN);
        assertThat(ReportBuilderTest.text(t, regular, "train endpoint error mean")).isEqualTo(PaperValues.NOT_GIVEN);
        assertThat(ReportBuilderTest.text(t, row(t, "source", "paper, Table III irregular"), "endpoint error mean"))
                .isEqualTo("0.0430");
        assertThat(ReportBuilderTest.text(t, row(t, "source", "issue 9 target", "kind", "cones"),
                "endpoint error mean")).isEqualTo("0.010");
        assertThat(ReportBuilderTest.text(t, row(t, "source", "issue 9 target", "kind", "polygons"),
                "endpoint error mean")).isEqualTo("0.022");
        assertThat(t.rows()).hasSize(3 + 3 + 4);
    }

    @Test
    void theKindIsReadFromTheConstraintNotTheLabel() {
        Table t = ReportBuilderTest.table(misnamedReport, "family");
        assertThat(ReportBuilderTest.text(t, 0, "shape")).isEqualTo("polygon-A");
        assertThat(ReportBuilderTest.text(t, 0, "kind")).isEqualTo("cone");
        assertThat(ReportBuilderTest.text(t, 1, "shape")).isEqualTo("cone-B");
        assertThat(ReportBuilderTest.text(t, 1, "kind")).isEqualTo("polygon");
        assertThat(ReportBuilderTest.text(t, row(t, "kind", "cones"), "shape")).isEqualTo("mean over 1 joint");
    }

    @Test
    void theFamilyFigureIsEachJointsMeanEndpointErrorPerKindWithTheTargets() {
        List<Cell> cells = cells(family);
        Figure f = ReportBuilderTest.figure(familyReport, "fig-family");
        List<String> joints = joints(cells);
        assertThat(f.x().categories()).isEqualTo(joints);
        assertThat(f.seriesCount()).isEqualTo(2);
        assertThat(f.series()).extracting(Figure.Series::name).containsExactly("cones", "polygons");
        for (Figure.Series s : f.series()) {
            for (Figure.Point p : s.points()) {
                String joint = joints.get((int) p.x());
                List<Cell> runs = of(cells, joint, null);
                assertThat(p.x()).isEqualTo(joints.indexOf(joint));
                assertThat(s.name()).isEqualTo(runs.get(0).type() + "s");
                assertThat(p.y()).isCloseTo(mean(values(runs, "endpoint error")), within(1e-15));
                assertThat(p.yError()).isCloseTo(sd(values(runs, "endpoint error")), within(1e-15));
            }
        }
        assertThat(f.series().stream().mapToInt(s -> s.points().size()).sum()).isEqualTo(3);
        assertThat(f.levels()).extracting(Figure.Level::y).containsExactly(0.010, 0.022);
        assertThat(f.caption()).contains("one sample standard deviation", "issue 9's targets", "(2 repeats per point)");
        String[] csv = f.toCsv().split("\n");
        assertThat(csv).hasSize(1 + 3 + 2 + 3);
        assertThat(csv[4]).isEqualTo("marker,y,,0.01,,\"issue 9 target, cones: 0.010\"");
        assertThat(csv[6]).isEqualTo("category,x,0.0,,," + joints.get(0));
        // the ablation's figure: a pair of series per choice, named by the choice's label
        Figure a = ReportBuilderTest.figure(ablationReport, "fig-family");
        assertThat(a.series()).extracting(Figure.Series::name).containsExactly("cones, inheritance=darwinian",
                "polygons, inheritance=darwinian", "cones, inheritance=lamarckian", "polygons, inheritance=lamarckian");
    }

    @Test
    void theAblationTableIsTheFamilyMeanPerChoiceAndThePairedDifference() {
        List<Cell> cells = cells(ablation);
        Table t = ReportBuilderTest.table(ablationReport, "ablation");
        assertThat(t.columns()).startsWith("inheritance", "baseline", "kind", "joints", "runs");
        assertThat(t.rows()).hasSize(2 * 3);
        List<String> joints = joints(cells);
        for (String kind : List.of("cone", "polygon", "all")) {
            List<String> js = joints.stream().filter(j -> kind.equals("all")
                    || of(cells, j, null).get(0).type().equals(kind)).toList();
            String group = kind.equals("all") ? "all" : kind + "s";
            int base = row(t, "inheritance", "darwinian", "kind", group);
            int lam = row(t, "inheritance", "lamarckian", "kind", group);
            assertThat(ReportBuilderTest.text(t, base, "baseline")).isEqualTo("yes");
            assertThat(ReportBuilderTest.text(t, lam, "baseline")).isEmpty();
            assertThat(ReportBuilderTest.text(t, base, "pairs")).isEmpty();
            for (String m : List.of("endpoint error", "4-D distance", "test MSE", "hidden nodes", "links")) {
                List<Double> means = js.stream().map(j -> mean(values(of(cells, j, "lamarckian"), m))).toList();
                assertThat(ReportBuilderTest.number(t, lam, m + " mean")).as(m).isCloseTo(mean(means), within(1e-15));
                assertThat(ReportBuilderTest.number(t, lam, m + " sd over joints")).as(m)
                        .isCloseTo(sd(means), within(1e-15));
            }
            List<Double> d = new ArrayList<>();
            int better = 0;
            for (String j : js) {
                List<Double> dj = new ArrayList<>();
                for (Cell c : of(cells, j, "lamarckian")) {
                    Cell b = of(cells, j, "darwinian").stream().filter(x -> x.repeat() == c.repeat()).findFirst()
                            .orElseThrow();
                    assertThat(b.datasetSeed()).isEqualTo(c.datasetSeed()); // a pair shares its data
                    dj.add(c.endpoint() - b.endpoint());
                }
                d.addAll(dj);
                better += mean(dj) < 0 ? 1 : 0;
            }
            assertThat(ReportBuilderTest.number(t, lam, "pairs")).isEqualTo(d.size());
            assertThat(ReportBuilderTest.number(t, lam, "endpoint difference mean")).isCloseTo(mean(d), within(1e-15));
            assertThat(ReportBuilderTest.number(t, lam, "endpoint difference sd")).isCloseTo(sd(d), within(1e-15));
            assertThat(ReportBuilderTest.number(t, lam, "endpoint difference paired SE"))
                    .isCloseTo(sd(d) / Math.sqrt(d.size()), within(1e-15));
            assertThat(ReportBuilderTest.number(t, lam, "joints paired")).isEqualTo(js.size());
            assertThat(ReportBuilderTest.number(t, lam, "joints better")).isEqualTo(better);
        }
    }

    @Test
    void thePerJointTableIsEachJointsPairedDifference() {
        List<Cell> cells = cells(ablation);
        Table t = ReportBuilderTest.table(ablationReport, "ablation-joints");
        assertThat(t.columns()).containsExactly("inheritance", "joint", "kind", "pairs", "baseline endpoint error mean",
                "endpoint error mean", "endpoint difference mean", "endpoint difference (% of baseline)",
                "endpoint difference paired SE", "pairs better");
        List<String> joints = joints(cells);
        // the baseline has no row of its own; every other choice one per joint, in the family's order
        assertThat(t.rows()).hasSize(joints.size());
        for (int i = 0; i < joints.size(); i++) {
            String j = joints.get(i);
            assertThat(ReportBuilderTest.text(t, i, "joint")).isEqualTo(j);
            assertThat(ReportBuilderTest.text(t, i, "inheritance")).isEqualTo("lamarckian");
            assertThat(ReportBuilderTest.text(t, i, "kind")).isEqualTo(of(cells, j, null).get(0).type());
            List<Double> lam = new ArrayList<>(), base = new ArrayList<>(), d = new ArrayList<>();
            for (Cell c : of(cells, j, "lamarckian")) {
                Cell b = of(cells, j, "darwinian").stream().filter(x -> x.repeat() == c.repeat()).findFirst()
                        .orElseThrow();
                lam.add(c.endpoint());
                base.add(b.endpoint());
                d.add(c.endpoint() - b.endpoint());
            }
            assertThat(ReportBuilderTest.number(t, i, "pairs")).isEqualTo(d.size());
            assertThat(ReportBuilderTest.number(t, i, "baseline endpoint error mean")).isCloseTo(mean(base),
                    within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "endpoint error mean")).isCloseTo(mean(lam), within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "endpoint difference mean")).isCloseTo(mean(d), within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "endpoint difference (% of baseline)"))
                    .isCloseTo(100 * mean(d) / mean(base), within(1e-12));
            assertThat(ReportBuilderTest.number(t, i, "endpoint difference paired SE"))
                    .isCloseTo(sd(d) / Math.sqrt(d.size()), within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "pairs better"))
                    .isEqualTo(d.stream().filter(x -> x < 0).count());
        }
    }

    @Test
    void aPairIsAJointAndRepeatWhoseTwoCellsAreBothComplete(@TempDir Path dir) throws Exception {
        // without the baseline's first cell (the first joint, repeat 1), that joint has one pair left
        Path partial = ReportBuilderTest.copy(ablation, dir.resolve("partial"),
                p -> !p.toString().replace('\\', '/').equals("cells/0000/summary.json"));
        List<Cell> cells = cells(ablation);
        Report r = ReportBuilder.build(SweepResults.read(partial), 0);
        Table t = ReportBuilderTest.table(r, "ablation");
        String kind = cells.get(0).type() + "s";
        int lam = row(t, "inheritance", "lamarckian", "kind", kind);
        Table full = ReportBuilderTest.table(ablationReport, "ablation");
        assertThat(ReportBuilderTest.number(t, lam, "pairs"))
                .isEqualTo(ReportBuilderTest.number(full, row(full, "inheritance", "lamarckian", "kind", kind),
                        "pairs") - 1);
        assertThat(ReportBuilderTest.number(t, row(t, "inheritance", "darwinian", "kind", kind), "runs"))
                .isEqualTo(ReportBuilderTest.number(full, row(full, "inheritance", "darwinian", "kind", kind),
                        "runs") - 1);
        assertThat(r.introduction()).contains("**Cells reported: 11 of 12 complete**");
    }

    @Test
    void aSweepJsonAndCellsJsonOfDifferentSweepsAreRefusedInOneLine(@TempDir Path dir) throws Exception {
        Path mixed = Files.createDirectories(dir.resolve("mixed"));
        Files.copy(ablation.resolve("sweep.json"), mixed.resolve("sweep.json"));
        Files.copy(family.resolve("cells.json"), mixed.resolve("cells.json"));
        assertThatThrownBy(() -> SweepResults.read(mixed)).isInstanceOf(InputFileException.class)
                .hasMessage(mixed + ": sweep.json varies [limb, constraint, evolution.lamarckian] but cells.json lists"
                        + " the keys [limb, constraint]; they are not one sweep's files");
        Path counted = Files.createDirectories(dir.resolve("counted"));
        Files.copy(family.resolve("sweep.json"), counted.resolve("sweep.json"));
        Files.writeString(counted.resolve("cells.json"), Files.readString(family.resolve("cells.json"))
                .replace("\"repeats\" : 2", "\"repeats\" : 3"));
        assertThatThrownBy(() -> SweepResults.read(counted)).isInstanceOf(InputFileException.class)
                .hasMessage(counted.resolve("cells.json") + ": lists 6 cells, but sweep.json's 3 combinations of 3"
                        + " repeats make 9");
        Path unkeyed = Files.createDirectories(dir.resolve("unkeyed"));
        Files.writeString(unkeyed.resolve("sweep.json"), "{\"vary\": [{\"values\": [1]}]}");
        Files.copy(family.resolve("cells.json"), unkeyed.resolve("cells.json"));
        assertThatThrownBy(() -> SweepResults.read(unkeyed)).isInstanceOf(InputFileException.class)
                .hasMessage(unkeyed.resolve("sweep.json") + ": vary[0]: must name its keys and list its values");
    }

    @Test
    void theAblationFigureIsTheFamilyMeanPerChoiceWithItsStandardErrorOverJoints() {
        List<Cell> cells = cells(ablation);
        Figure f = ReportBuilderTest.figure(ablationReport, "fig-ablation");
        assertThat(f.x().categories()).containsExactly("inheritance=darwinian", "inheritance=lamarckian");
        assertThat(f.series()).extracting(Figure.Series::name).containsExactly("cones", "polygons");
        List<String> polygons = joints(cells).stream().filter(j -> of(cells, j, null).get(0).type().equals("polygon"))
                .toList();
        assertThat(polygons).hasSize(2);
        List<String> choices = List.of("darwinian", "lamarckian");
        for (int c = 0; c < 2; c++) {
            String inheritance = choices.get(c);
            List<Double> means = polygons.stream().map(j -> mean(values(of(cells, j, inheritance),
                    "endpoint error"))).toList();
            Figure.Point p = f.series().get(1).points().get(c);
            assertThat(Math.round(p.x())).isEqualTo(c);
            assertThat(p.y()).isCloseTo(mean(means), within(1e-15));
            assertThat(p.yError()).isCloseTo(sd(means) / Math.sqrt(2), within(1e-15));
        }
        // one cone: no error bar; the baseline's family means as levels
        assertThat(f.series().get(0).points().get(0).yError()).isNaN();
        assertThat(f.levels()).extracting(Figure.Level::y).containsExactly(f.series().get(0).points().get(0).y(),
                f.series().get(1).points().get(0).y());
        assertThat(f.caption()).contains("standard error of that mean over the joints");
    }

    @Test
    void thePairedFigureIsEachChoicesMeanDifferenceFromTheBaselineWithItsPairedStandardError() {
        List<Cell> cells = cells(ablation);
        Figure f = ReportBuilderTest.figure(ablationReport, "fig-ablation-paired");
        assertThat(f.x().categories()).containsExactly("inheritance=lamarckian");
        assertThat(f.series()).extracting(Figure.Series::name).containsExactly("cones", "polygons", "all");
        // by hand: lamarckian minus darwinian, joint by joint and repeat by repeat (they share the dataset seed)
        List<Double> all = new java.util.ArrayList<>(), polygons = new java.util.ArrayList<>();
        for (String j : joints(cells)) {
            for (Cell lam : of(cells, j, "lamarckian")) {
                Cell dar = of(cells, j, "darwinian").stream().filter(c -> c.repeat() == lam.repeat()).findFirst()
                        .orElseThrow();
                assertThat(dar.datasetSeed()).isEqualTo(lam.datasetSeed());
                all.add(lam.endpoint() - dar.endpoint());
                if (lam.type().equals("polygon")) {
                    polygons.add(lam.endpoint() - dar.endpoint());
                }
            }
        }
        assertThat(all).hasSize(6);
        Figure.Point a = f.series().get(2).points().get(0);
        assertThat(a.y()).isCloseTo(mean(all), within(1e-15));
        assertThat(a.yError()).isCloseTo(sd(all) / Math.sqrt(6), within(1e-15));
        Figure.Point p = f.series().get(1).points().get(0);
        assertThat(p.y()).isCloseTo(mean(polygons), within(1e-15));
        assertThat(p.yError()).isCloseTo(sd(polygons) / Math.sqrt(polygons.size()), within(1e-15));
        assertThat(f.levels()).extracting(Figure.Level::y).containsExactly(0.0);
        // the three series apart at the choice, "all" in the middle
        assertThat(f.series()).extracting(s -> s.points().get(0).x()).containsExactly(-0.2, 0.0, 0.2);
        assertThat(f.caption()).contains("paired standard error");
    }
}
