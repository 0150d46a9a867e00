package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;
import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.xml.sax.InputSource;

/**
 * {@code evojoint report} of a family ablation (samples/sweeps/tiny-ablation.json: three joints with and without
 * Lamarckian inheritance, two repeats): the family and ablation files, their plots read back (labels as SVG text
 * in legends and ticks, the targets and baselines, the data CSVs), and the same bytes from a second report.
 */
class CliFamilyReportTest {

    @TempDir
    static Path tmp;
    static Path sweep, report;
    static List<String> joints;

    @BeforeAll
    static void runTheTinyAblationAndReport() throws IOException {
        sweep = tmp.resolve("sweep");
        CliRun s = CliRun.of("sweep", CliRun.sample("sweeps/tiny-ablation.json"), "--out", sweep, "-t", "1", "-q");
        assertThat(s.exitCode()).as(s.err()).isZero();
        report = tmp.resolve("report");
        CliRun r = CliRun.of("report", sweep, "--out", report, "--fig5-cells", "0");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("report of 12 of 12 cells: 7 tables, 3 figures, 27 files in " + report);
        joints = Files.readAllLines(report.resolve("family.csv")).stream().skip(1).map(l -> l.split(",")[2])
                .filter(j -> j.matches("[pc]\\d\\d-.*")).distinct().toList();
        assertThat(joints).hasSize(3);
    }

    static List<String> svgTexts(String name) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
        Document d = f.newDocumentBuilder().parse(new InputSource(new StringReader(
                Files.readString(report.resolve(name)))));
        return CliReportTest.texts(d);
    }

    @Test
    void theFamilyAndAblationFilesAreWrittenAndIndexed() throws IOException {
        assertThat(CliReportTest.files(report).keySet()).contains("family.csv", "family.md", "ablation.csv",
                "ablation.md", "ablation-joints.csv", "ablation-joints.md", "fig-family.png", "fig-family.svg", "fig-family.csv", "fig-family.md",
                "fig-ablation.png", "fig-ablation.svg", "fig-ablation.csv", "fig-ablation.md", "fig-ablation-paired.png",
                "fig-ablation-paired.csv", "fig-ablation-paired.md", "valid-poses.csv",
                "valid-poses.md", "steep.csv", "steep.md");
        String index = Files.readString(report.resolve("index.md"));
        assertThat(index).contains("### The family: per joint and over the joints",
                "Data: [ablation.csv](ablation.csv)", "](fig-family.png)", "[data (CSV)](fig-ablation.csv)", "| issue 9 target |",
                "### Valid poses: the dead zone on the family",
                "### Where the error lies: the exact correction's steep places");
        for (String f : List.of("fig-family.png", "fig-ablation.png")) {
            BufferedImage image = ImageIO.read(report.resolve(f).toFile());
            assertThat(image.getWidth()).as(f).isEqualTo(960);
            assertThat(image.getHeight()).as(f).isEqualTo(600);
        }
    }

    @Test
    void theFiguresShowTheLabelsAsText() throws Exception {
        List<String> family = svgTexts("fig-family.svg");
        assertThat(family).contains("The family: mean endpoint error per joint", "joint",
                "cones, inheritance=darwinian", "polygons, inheritance=darwinian", "cones, inheritance=lamarckian",
                "polygons, inheritance=lamarckian", "issue 9 target, cones: 0.010", "issue 9 target, polygons: 0.022");
        assertThat(family).containsAll(joints);
        List<String> ablation = svgTexts("fig-ablation.svg");
        assertThat(ablation).contains("inheritance=darwinian", "inheritance=lamarckian", "cones", "polygons", "choice")
                .anyMatch(t -> t.startsWith("baseline, cones: ")).anyMatch(t -> t.startsWith("baseline, polygons: "));
    }

    @Test
    void theDataCsvsHaveTheSeriesLevelsAndCategories() throws IOException {
        List<String> family = Files.readAllLines(report.resolve("fig-family.csv"));
        assertThat(family.get(0)).isEqualTo("series,axis,x,y,y_error,label");
        // 4 series (two kinds by two choices), a point per joint and choice, 2 targets, 3 joint names
        assertThat(family).hasSize(1 + 6 + 2 + 3);
        assertThat(family.stream().skip(1).limit(6).map(l -> l.substring(0, l.indexOf("\",") + 1)).distinct())
                .hasSize(4);
        assertThat(family.subList(9, 12)).containsExactly("category,x,0.0,,," + joints.get(0),
                "category,x,1.0,,," + joints.get(1), "category,x,2.0,,," + joints.get(2));
        List<String> ablation = Files.readAllLines(report.resolve("fig-ablation.csv"));
        assertThat(ablation).hasSize(1 + 2 * 2 + 2 + 2).contains("category,x,0.0,,,inheritance=darwinian",
                "category,x,1.0,,,inheritance=lamarckian");
        assertThat(Files.readAllLines(report.resolve("ablation.csv"))).hasSize(1 + 2 * 3);
        assertThat(Files.readAllLines(report.resolve("family.csv"))).hasSize(1 + 2 * (3 + 3) + 4);
    }

    @Test
    void aBaselineSweepAddsTheComparisonFilesWhichALaterReportWithoutItRemoves() throws IOException {
        Path compared = tmp.resolve("compared");
        CliRun r = CliRun.of("report", sweep, "--out", compared, "--fig5-cells", "0", "--baseline", sweep);
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("report of 12 of 12 cells: 9 tables, 5 figures, 39 files in " + compared);
        List<String> names = List.of("comparison.csv", "comparison.md", "comparison-joints.csv",
                "comparison-joints.md", "fig-comparison.png", "fig-comparison.svg",
                "fig-comparison.csv", "fig-comparison.md", "fig-comparison-paired.png", "fig-comparison-paired.svg",
                "fig-comparison-paired.csv", "fig-comparison-paired.md");
        assertThat(CliReportTest.files(compared).keySet()).containsAll(names);
        // the sweep against itself: its baseline choice (darwinian) pairs with itself, differences of zero
        List<String> rows = Files.readAllLines(compared.resolve("comparison.csv"));
        assertThat(rows.get(0)).startsWith("sweep,inheritance,baseline,kind,joints,runs,");
        assertThat(rows).hasSize(1 + 3 * 3);
        List<String> columns = List.of(rows.get(0).split(","));
        int mean = columns.indexOf("endpoint difference mean"), pairs = columns.indexOf("pairs");
        String darwinianAll = rows.stream().filter(l -> l.contains(",darwinian,,all,")).findFirst().orElseThrow();
        assertThat(darwinianAll.split(",")[pairs]).isEqualTo("6");
        assertThat(Double.parseDouble(darwinianAll.split(",")[mean])).isZero();
        String lamarckianAll = rows.stream().filter(l -> l.contains(",lamarckian,,all,")).findFirst().orElseThrow();
        assertThat(Double.parseDouble(lamarckianAll.split(",")[mean])).isNotZero();
        assertThat(Files.readString(compared.resolve("index.md"))).contains(
                "### Comparison: each choice over the family", "](fig-comparison-paired.png)");
        CliRun again = CliRun.of("report", sweep, "--out", compared, "--fig5-cells", "0");
        assertThat(again.exitCode()).as(again.err()).isZero();
        assertThat(CliReportTest.files(compared).keySet()).doesNotContainAnyElementsOf(names)
                .isEqualTo(CliReportTest.files(report).keySet());
    }

    @Test
    void aSecondReportGivesTheSameBytes() throws IOException {
        Path again = tmp.resolve("again");
        CliRun r = CliRun.of("report", sweep, "--out", again, "--fig5-cells", "0");
        assertThat(r.exitCode()).as(r.err()).isZero();
        Map<String, byte[]> first = CliReportTest.files(report), second = CliReportTest.files(again);
        assertThat(second.keySet()).isEqualTo(first.keySet());
        first.forEach((name, bytes) -> assertThat(second.get(name)).as(name).isEqualTo(bytes));
    }
}
