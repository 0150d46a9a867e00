package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.evojoint.report.FamilyReportTest.Cell;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepReader;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A sweep set against another over the same family ({@code report --baseline}): samples/sweeps/tiny-family.json
 * as the baseline and the same sweep with 20 epochs instead of 10 (the same seeds, cell for cell), the comparison
 * table's paired differences against hand computations from the two sweeps' summary.json files; a sweep against
 * itself; and the refusals: other seeds, no family.
 */
class SweepComparisonTest {

    @TempDir
    static Path tmp;
    static Path family, longer, reseeded, unlabelled;
    static Report report;

    static String variant(String name, int epochs, int seed) throws Exception {
        return Files.readString(Samples.file("sweeps/tiny-family.json"))
                .replace("\"name\": \"tiny-family\"", "\"name\": \"" + name + "\"")
                .replace("\"maxEpochs\": 10", "\"maxEpochs\": " + epochs)
                .replace("\"seed\": 1\n", "\"seed\": " + seed + "\n");
    }

    @BeforeAll
    static void runSweeps() throws Exception {
        family = tmp.resolve("family");
        longer = tmp.resolve("longer");
        reseeded = tmp.resolve("reseeded");
        unlabelled = tmp.resolve("unlabelled");
        FamilyReportTest.run(Sweep.of(SweepReader.read(Samples.file("sweeps/tiny-family.json"))), family);
        FamilyReportTest.run(Sweep.of(SweepReader.parse(variant("longer", 20, 1), null)), longer);
        FamilyReportTest.run(Sweep.of(SweepReader.parse(variant("reseeded", 10, 2), null)), reseeded);
        FamilyReportTest.run(Sweep.of(SweepReader.parse("""
                {"format": "evojoint-sweep", "version": 1, "name": "unlabelled",
                 "base": {"constraint": {"type": "cone", "radiusDeg": 40},
                          "dataset": {"train": 40, "validation": 20, "test": 20},
                          "evolution": {"population": 4, "generations": 1, "maxHidden": 2},
                          "training": {"maxEpochs": 5}},
                 "vary": [{"key": "evolution.population", "values": [4]}], "repeats": 1, "seed": 1}
                """, null)), unlabelled);
        report = ReportBuilder.build(SweepResults.read(longer), 0, SweepResults.read(family));
    }

    @Test
    void theVariantRunsDifferFromTheBaselinesOnTheSameDatasets() {
        List<Cell> base = FamilyReportTest.cells(family), variant = FamilyReportTest.cells(longer);
        assertThat(variant).extracting(Cell::datasetSeed).isEqualTo(base.stream().map(Cell::datasetSeed).toList());
        assertThat(variant).extracting(Cell::endpoint).isNotEqualTo(base.stream().map(Cell::endpoint).toList());
    }

    @Test
    void theComparisonIsTheMeanOfThePairedDifferences() {
        assertThat(report.tables()).extracting(Table::id).containsExactly("cells", "table3", "family",
                "valid-poses", "steep", "comparison", "comparison-joints");
        assertThat(report.figures()).extracting(Figure::id).containsExactly("fig-family", "fig-comparison",
                "fig-comparison-paired");
        Table t = ReportBuilderTest.table(report, "comparison");
        assertThat(t.columns()).startsWith("sweep", "baseline", "kind", "joints", "runs");
        assertThat(t.note()).contains("Each choice of the sweep `longer` (`" + longer + "`), each combination",
                "the runs of the sweep `tiny-family` (`" + family + "`), its first choice,");
        List<Cell> base = FamilyReportTest.cells(family), variant = FamilyReportTest.cells(longer);
        for (String kind : List.of("cones", "polygons", "all")) {
            List<Double> d = new ArrayList<>();
            List<String> joints = new ArrayList<>();
            int better = 0;
            for (String joint : FamilyReportTest.joints(base)) {
                List<Cell> b = FamilyReportTest.of(base, joint, null), v = FamilyReportTest.of(variant, joint, null);
                if (!kind.equals("all") && !kind.startsWith(b.get(0).type())) {
                    continue;
                }
                double sum = 0;
                for (int r = 0; r < b.size(); r++) {
                    d.add(v.get(r).endpoint() - b.get(r).endpoint());
                    sum += v.get(r).endpoint() - b.get(r).endpoint();
                }
                joints.add(joint);
                better += sum < 0 ? 1 : 0;
            }
            int b = FamilyReportTest.row(t, "sweep", "tiny-family", "kind", kind);
            int v = FamilyReportTest.row(t, "sweep", "longer", "kind", kind);
            assertThat(ReportBuilderTest.text(t, b, "baseline")).isEqualTo("yes");
            assertThat(ReportBuilderTest.text(t, b, "pairs")).isEmpty();
            assertThat(ReportBuilderTest.number(t, v, "pairs")).as(kind).isEqualTo(d.size());
            assertThat(ReportBuilderTest.number(t, v, "joints paired")).as(kind).isEqualTo(joints.size());
            assertThat(ReportBuilderTest.number(t, v, "joints better")).as(kind).isEqualTo(better);
            assertThat(ReportBuilderTest.number(t, v, "endpoint difference mean")).as(kind)
                    .isCloseTo(FamilyReportTest.mean(d), within(1e-15));
            if (d.size() > 1) {
                assertThat(ReportBuilderTest.number(t, v, "endpoint difference paired SE")).as(kind)
                        .isCloseTo(FamilyReportTest.sd(d) / Math.sqrt(d.size()), within(1e-15));
            }
        }
        assertThat(ReportBuilderTest.number(t, FamilyReportTest.row(t, "sweep", "longer", "kind", "all"), "pairs"))
                .isEqualTo(6);
    }

    @Test
    void theSweepsOwnFamilyTableIsUnchangedByTheBaseline() throws Exception {
        Report alone = ReportBuilder.build(SweepResults.read(longer), 0);
        assertThat(ReportBuilderTest.table(report, "family").rows())
                .isEqualTo(ReportBuilderTest.table(alone, "family").rows());
    }

    @Test
    void aSweepAgainstItselfDiffersByNothing() {
        Report self = ReportBuilder.build(SweepResults.read(family), 0, SweepResults.read(family));
        Table t = ReportBuilderTest.table(self, "comparison");
        // the two have one name, so they are shown by their directories
        int v = FamilyReportTest.row(t, "sweep", family.toString(), "baseline", "", "kind", "all");
        assertThat(ReportBuilderTest.number(t, v, "pairs")).isEqualTo(6);
        assertThat(ReportBuilderTest.number(t, v, "endpoint difference mean")).isZero();
        assertThat(ReportBuilderTest.number(t, v, "joints better")).isZero();
        Table perJoint = ReportBuilderTest.table(self, "comparison-joints");
        assertThat(perJoint.rows()).hasSize(3);
        for (int i = 0; i < 3; i++) {
            assertThat(ReportBuilderTest.number(perJoint, i, "pairs")).isEqualTo(2);
            assertThat(ReportBuilderTest.number(perJoint, i, "endpoint difference mean")).isZero();
            assertThat(ReportBuilderTest.number(perJoint, i, "endpoint error mean"))
                    .isEqualTo(ReportBuilderTest.number(perJoint, i, "baseline endpoint error mean"));
            assertThat(ReportBuilderTest.number(perJoint, i, "pairs better")).isZero();
        }
    }

    @Test
    void thePerJointComparisonPairsEachJointsRunsWithTheBaselineSweeps() {
        Table t = ReportBuilderTest.table(report, "comparison-joints");
        assertThat(t.columns()).startsWith("sweep", "joint", "kind", "pairs");
        List<Cell> base = FamilyReportTest.cells(family), variant = FamilyReportTest.cells(longer);
        List<String> joints = FamilyReportTest.joints(base);
        assertThat(t.rows()).hasSize(joints.size());
        for (int i = 0; i < joints.size(); i++) {
            List<Cell> b = FamilyReportTest.of(base, joints.get(i), null);
            List<Cell> v = FamilyReportTest.of(variant, joints.get(i), null);
            List<Double> d = new ArrayList<>();
            for (int r = 0; r < b.size(); r++) {
                d.add(v.get(r).endpoint() - b.get(r).endpoint());
            }
            assertThat(ReportBuilderTest.text(t, i, "sweep")).isEqualTo("longer");
            assertThat(ReportBuilderTest.text(t, i, "joint")).isEqualTo(joints.get(i));
            assertThat(ReportBuilderTest.number(t, i, "baseline endpoint error mean"))
                    .isCloseTo(FamilyReportTest.mean(b.stream().map(Cell::endpoint).toList()), within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "endpoint difference mean"))
                    .isCloseTo(FamilyReportTest.mean(d), within(1e-15));
            assertThat(ReportBuilderTest.number(t, i, "pairs better")).isEqualTo(d.stream().filter(x -> x < 0).count());
        }
    }

    @Test
    void otherSeedsOrNoFamilyAreRefusedInOneLine() {
        assertThatThrownBy(() -> ReportBuilder.build(SweepResults.read(reseeded), 0, SweepResults.read(family)))
                .isInstanceOf(SweepComparison.NoPairException.class)
                .hasMessage(reseeded + " and " + family + " have no pair of complete cells of the same joint (label,"
                        + " limb axis and constraint), repeat and dataset seed; --baseline compares two sweeps run"
                        + " with the same seeds over one family");
        assertThatThrownBy(() -> ReportBuilder.build(SweepResults.read(family), 0, SweepResults.read(unlabelled)))
                .isInstanceOf(SweepComparison.NoPairException.class)
                .hasMessageStartingWith(unlabelled + ": the sweep varies no family").hasMessageNotContaining("\n");
    }
}
