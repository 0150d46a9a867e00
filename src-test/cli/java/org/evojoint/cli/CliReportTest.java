package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import javax.imageio.ImageIO;
import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.w3c.dom.Document;
import org.w3c.dom.NodeList;
import org.xml.sax.InputSource;

/**
 * {@code evojoint report} on the command line: samples/sweeps/tiny-report.json run once, reported, its plots read
 * back (PNG sizes, SVG text and series, data CSVs), a reduced copy reported to the same bytes, and bad inputs
 * refused in one line.
 */
class CliReportTest {

    @TempDir
    static Path tmp;
    static Path sweep, report;

    /** What the project commits of a sweep: the index, and per cell what a report needs. */
    static final Set<String> REDUCED = Set.of("config.json", "summary.json", "generations.csv", "best-net.json");

    @BeforeAll
    static void runTheTinySweepAndReport() {
        sweep = tmp.resolve("sweep");
        CliRun s = CliRun.of("sweep", CliRun.sample("sweeps/tiny-report.json"), "--out", sweep, "-t", "1", "-q");
        assertThat(s.exitCode()).as(s.err()).isZero();
        CliRun r = CliRun.of("report", sweep);
        assertThat(r.exitCode()).as(r.err()).isZero();
        report = sweep.resolve("report");
        assertThat(r.out()).isEqualTo("report of 8 of 8 cells: 3 tables, 9 figures, 43 files in " + report + "; see "
                + report.resolve("index.md") + System.lineSeparator());
    }

    static Map<String, byte[]> files(Path dir) throws IOException {
        Map<String, byte[]> out = new TreeMap<>();
        try (Stream<Path> s = Files.list(dir)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                out.put(p.getFileName().toString(), Files.readAllBytes(p));
            }
        }
        return out;
    }

    @Test
    void pngsHaveTheChartSize() throws IOException {
        for (String f : List.of("fig3.png", "fig9.png", "fig5-0006.png")) {
            BufferedImage image = ImageIO.read(report.resolve(f).toFile());
            assertThat(image.getWidth()).as(f).isEqualTo(960);
            assertThat(image.getHeight()).as(f).isEqualTo(600);
        }
    }

    @Test
    void svgsAreXmlWithTheAxisLabelsAndOneLegendEntryPerSeries() throws Exception {
        Document fig3 = svg("fig3.svg");
        List<String> texts = texts(fig3);
        assertThat(texts).contains("cone radius (degrees)", "test MSE", "hidden nodes",
                "Fig. 3: test MSE and hidden nodes against the cone radius");
        assertThat(texts).filteredOn(t -> t.startsWith("test MSE, ") || t.startsWith("hidden nodes, ")).containsExactlyInAnyOrder(
                "test MSE, dataset.hemisphere=\"as-sampled\"", "hidden nodes, dataset.hemisphere=\"as-sampled\"",
                "test MSE, dataset.hemisphere=\"canonical\"", "hidden nodes, dataset.hemisphere=\"canonical\"");
        List<String> fig10 = texts(svg("fig10.svg"));
        assertThat(fig10).contains("cone radius (degrees)", "angle between components (degrees)", "test MSE",
                "PC1 angle", "PC2 angle", "PC3 angle", "AMB test MSE", "non-AMB test MSE");
        // Fig. 9's points are labelled with their radius
        assertThat(texts(svg("fig9.svg"))).contains("60°", "120°", "AMB test MSE", "non-AMB test MSE");
        // Fig. 5: the cone's boundary marker and four series of points
        Document fig5 = svg("fig5-0000.svg");
        assertThat(texts(fig5)).contains("boundary (60°)", "4-D distance, valid", "4-D distance, invalid",
                "endpoint error, valid", "endpoint error, invalid");
        assertThat(fig5.getElementsByTagName("ellipse").getLength() + fig5.getElementsByTagName("circle").getLength()
                + fig5.getElementsByTagName("path").getLength()).isGreaterThanOrEqualTo(2 * 40);
    }

    static Document svg(String name) throws Exception {
        DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
        f.setNamespaceAware(true);
        f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
        return f.newDocumentBuilder().parse(new InputSource(new StringReader(Files.readString(report.resolve(name)))));
    }

    static List<String> texts(Document d) {
        NodeList n = d.getElementsByTagNameNS("*", "text");
        List<String> out = new ArrayList<>();
        for (int i = 0; i < n.getLength(); i++) {
            out.add(n.item(i).getTextContent());
        }
        return out;
    }

    @Test
    void eachPlotsDataCsvHasItsSeriesAndPoints() throws IOException {
        List<String> fig3 = Files.readAllLines(report.resolve("fig3.csv"));
        assertThat(fig3.get(0)).isEqualTo("series,axis,x,y,y_error,label");
        assertThat(fig3).hasSize(1 + 4 * 2).allMatch(l -> csvFields(l) == 6);
        assertThat(fig3.stream().skip(1).map(l -> l.substring(0, l.lastIndexOf("\",") + 1)).distinct()).hasSize(4);
        List<String> fig10 = Files.readAllLines(report.resolve("fig10.csv"));
        assertThat(fig10).hasSize(1 + 5 * 2);
        assertThat(fig10.stream().filter(l -> l.contains(",y2,"))).hasSize(2 * 2);
        List<String> fig5 = Files.readAllLines(report.resolve("fig5-0002.csv"));
        assertThat(fig5).hasSize(1 + 2 * 40 + 1).last().isEqualTo("marker,x,60.0,,,boundary (60°)");
        List<String> table3 = Files.readAllLines(report.resolve("table3.csv"));
        assertThat(table3).hasSize(1 + 4 + 1);
        assertThat(table3.get(0)).startsWith("source,constraint.radiusDeg,dataset.hemisphere,runs,test MSE min,");
        assertThat(table3.get(5)).startsWith("\"paper, Table III regular\",,,5,4.79E-05,7.86E-04,3.31E-04,not given,");
        assertThat(Files.readAllLines(report.resolve("cells.csv"))).hasSize(1 + 8);
        assertThat(Files.readAllLines(report.resolve("amb.csv"))).hasSize(1 + 2);
    }

    /** Fields of a CSV line whose quoted fields hold no quotes or line breaks. */
    static int csvFields(String line) {
        int n = 1;
        boolean quoted = false;
        for (char c : line.toCharArray()) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                n++;
            }
        }
        return n;
    }

    @Test
    void theIndexShowsEveryTableAndLinksEveryFigure() throws IOException {
        String index = Files.readString(report.resolve("index.md"));
        assertThat(index).startsWith("# Report: sweep tiny-report\n").contains("**Cells reported: 8 of 8 complete**")
                .contains("| paper, Table III regular |").contains("Data: [amb.csv](amb.csv)");
        for (String fig : List.of("fig3", "fig4", "fig9", "fig10", "fig11", "fig5-0000", "fig5-0002", "fig5-0004",
                "fig5-0006")) {
            assertThat(index).contains("](" + fig + ".png)\n").contains("[SVG](" + fig + ".svg)")
                    .contains("[data (CSV)](" + fig + ".csv)");
        }
        assertThat(index).contains("centred PCA").contains("sample standard deviation").contains("(2 repeats per point)");
        // each table's and figure's section also stands alone, for a document that includes one of them
        for (String part : List.of("cells", "table3", "amb", "fig3", "fig9", "fig5-0006")) {
            String section = Files.readString(report.resolve(part + ".md"));
            assertThat(section).startsWith("### ").endsWith(".csv)\n");
            assertThat(index).contains(section);
        }
    }

    /**
     * SHA-256 of each Markdown and CSV file of the tiny report as evojoint wrote it before labels and families
     * were reported (commit 29e0632): a sweep without labels keeps its report byte for byte.
     */
    static final String BEFORE_FAMILIES = """
            amb.csv 97aec8fb138e22f027f34a54f7840da4e927522479e7fab19b3335baf407bcec
            amb.md 5f7645a9e4e1c1bceddd1e9e5d9672d4a8918be94513a3047732000621e94fad
            cells.csv 5cde93cee193d873eed57494703792850f86668d52ee8d0bff3acf9398843f82
            cells.md 63fe7b46d5f24d172298afb4481d55c098450c8fbdc433db602ed0c008d4ad4e
            fig10.csv c9eca6dc4a36963eebf97c2cd34a8453d4787417dca070dba219e535ce46e11d
            fig10.md 3cb31f3ab00e860fd64e4fca95df0f32bc217ce6cf1bd8b84b59b4ad256bb8b0
            fig11.csv c156a215da000f060aba2a43742a2c3ee78a0e76cdccb4a8adcd557f8f8ff763
            fig11.md 8c13814208df7e11b23e6005fd51fc3badcec925afa8b364efe695c66d38d57b
            fig3.csv 1b44ab592643bfac02007100d3efcfea7919d98c88e42d5a9598e35d29ea4e35
            fig3.md b738e06cd6af7e84ceb4c149bfb9a86c4ffbe86f3c215739f36fc658309bc8dc
            fig4.csv d013d09356d93e5d607cce8ece5e6cfc90757e26d51f1331f7f0bbc4d335dc60
            fig4.md 63653e1839023eb5ba79dd072786a3d2cc6d86c1cb719c799d63de4c8a5edbc4
            fig5-0000.csv ffc87e47a90fa21eed980bea6f714ba68fcfd625581e0fd297ad7f1102b6ae26
            fig5-0000.md db09edb416322b41cbab0dfbf33e121f7498922d98a8ef54d0cbfe4ecaf314ea
            fig5-0002.csv feade601b2486ab8d67fe5d536fac0985460f61e169fab187860cb7553efb3be
            fig5-0002.md ec30573588b649a086f818f8173f3b8eafc4e1d03761136c851704f90d7f99c1
            fig5-0004.csv 10def598770410a4d79df571918e1aa0a8adf9d4fdaa1c9952807a7c09e45034
            fig5-0004.md 147704cef11f2bb28f91e3ba9b7551361e01187babd3942b8564be32b1f50b3a
            fig5-0006.csv 067c2f3a57a70d7733a0b4318bdfbffc09b2d2d18545a9b4ed6820190e426071
            fig5-0006.md 420a2d1e89a152b76b9e6b764cb47194ca28bda7ec0f68eaba2d57733b3e70d9
            fig9.csv 217c046edf38a08daa432543e7ab6859cbe3820c091f95db73aee897fd3b6bd5
            fig9.md acc431cf525237fff954f2cdb2373a3b1ffa16cf00c1616ab0b98b4ab440083d
            index.md 60b6fcc356489e76a87241ae60e5f9c6c08d045e223c58fdf1da31cc9a3a3967
            table3.csv 81b5059f2d927e8a3a5ed26e39af5960f6018083d550905062c4977856810342
            table3.md 4a4d890ca02149aa0a041bcc3df59b2914b152fbab8ee6a897938c915e79ff9b
            """;

    @Test
    void aSweepWithoutLabelsGetsTheReportItGotBeforeFamiliesWereReported() throws Exception {
        Map<String, String> expected = new TreeMap<>();
        BEFORE_FAMILIES.lines().map(String::strip).filter(l -> !l.isEmpty())
                .forEach(l -> expected.put(l.substring(0, l.indexOf(' ')), l.substring(l.indexOf(' ') + 1)));
        Map<String, String> actual = new TreeMap<>();
        java.security.MessageDigest sha = java.security.MessageDigest.getInstance("SHA-256");
        for (Map.Entry<String, byte[]> f : files(report).entrySet()) {
            if (f.getKey().endsWith(".md") || f.getKey().endsWith(".csv")) {
                actual.put(f.getKey(), java.util.HexFormat.of().formatHex(sha.digest(f.getValue())));
            }
        }
        assertThat(actual).isEqualTo(expected).hasSize(25);
    }

    @Test
    void aReducedCopyGivesTheSameBytesAndSoDoesASecondRun(@TempDir Path dir) throws IOException {
        Path reduced = dir.resolve("reduced");
        Files.createDirectories(reduced);
        for (String f : List.of("sweep.json", "cells.json", "cells.csv")) {
            Files.copy(sweep.resolve(f), reduced.resolve(f));
        }
        try (Stream<Path> cells = Files.list(sweep.resolve("cells"))) {
            for (Path c : (Iterable<Path>) cells::iterator) {
                Path to = Files.createDirectories(reduced.resolve("cells").resolve(c.getFileName().toString()));
                for (String f : REDUCED) {
                    Files.copy(c.resolve(f), to.resolve(f));
                }
            }
        }
        CliRun r = CliRun.of("report", reduced, "--out", dir.resolve("r"));
        assertThat(r.exitCode()).as(r.err()).isZero();
        Map<String, byte[]> full = files(report), copy = files(dir.resolve("r"));
        assertThat(copy.keySet()).isEqualTo(full.keySet()).hasSize(43);
        for (String f : full.keySet()) {
            assertThat(copy.get(f)).as(f).isEqualTo(full.get(f));
        }
    }

    @Test
    void formatsAndFigureFiveCellsChooseTheFiles(@TempDir Path dir) throws IOException {
        assertThat(CliRun.of("report", sweep, "--out", dir).exitCode()).isZero();
        Files.writeString(dir.resolve("notes.md"), "the user's own");
        // again into the same directory: the earlier report's files this one does not have are removed
        CliRun r = CliRun.of("report", sweep, "--out", dir, "--formats", "svg", "--fig5-cells", "1");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(files(dir).keySet().stream().filter(f -> f.startsWith("fig5")).collect(Collectors.toList()))
                .containsExactly("fig5-0000.csv", "fig5-0000.md", "fig5-0000.svg");
        assertThat(files(dir).keySet()).noneMatch(f -> f.endsWith(".png")).contains("notes.md");
        assertThat(Files.readString(dir.resolve("index.md"))).contains("![Fig. 3: test MSE and hidden nodes against"
                + " the cone radius](fig3.svg)");
        assertThat(Files.readAllBytes(dir.resolve("fig3.svg"))).isEqualTo(Files.readAllBytes(report.resolve("fig3.svg")));
    }

    @Test
    void badInputsAreOneLineWithTheirExitCodes(@TempDir Path dir) throws IOException {
        Path notSweep = Files.createDirectories(dir.resolve("plain"));
        Path pending = Files.createDirectories(dir.resolve("pending"));
        Files.copy(sweep.resolve("sweep.json"), pending.resolve("sweep.json"));
        Files.copy(sweep.resolve("cells.json"), pending.resolve("cells.json"));
        Path damaged = dir.resolve("damaged");
        Files.createDirectories(damaged.resolve("cells/0000"));
        Files.copy(sweep.resolve("sweep.json"), damaged.resolve("sweep.json"));
        Files.copy(sweep.resolve("cells.json"), damaged.resolve("cells.json"));
        for (String f : REDUCED) {
            Files.copy(sweep.resolve("cells/0000").resolve(f), damaged.resolve("cells/0000").resolve(f));
        }
        Files.writeString(damaged.resolve("cells/0000/summary.json"), "{\"generations\": 2,");
        Path file = CliRun.write(dir, "file.txt", "not a directory");
        Object[][] cases = {
            {new Object[] {"report", dir.resolve("missing")}, ExitCodes.BAD_INPUT,
                "evojoint: " + dir.resolve("missing") + ": does not exist"},
            {new Object[] {"report", notSweep}, ExitCodes.BAD_INPUT,
                "evojoint: " + notSweep + ": is not a sweep directory (it has no sweep.json)"},
            {new Object[] {"report", pending}, ExitCodes.BAD_INPUT,
                "evojoint: " + pending + ": no complete cell yet (0 of 8 cells); nothing to report"},
            {new Object[] {"report", damaged}, ExitCodes.BAD_INPUT,
                "evojoint: " + damaged.resolve("cells/0000/summary.json") + ": "},
            {new Object[] {"report", sweep, "--out", file}, ExitCodes.IO_ERROR,
                "evojoint: " + file + ": is a file, not a directory; give a directory for the report"},
            {new Object[] {"report", sweep, "--out", file.resolve("below")}, ExitCodes.IO_ERROR,
                "evojoint: " + file.resolve("below") + ": cannot be created: " + file + " is a file"},
            {new Object[] {"report", sweep, "--out", Path.of("/proc/evojoint-report")}, ExitCodes.IO_ERROR,
                "evojoint: /proc/evojoint-report: cannot be created: "},
            {new Object[] {"report", sweep, "--formats", "png,gif"}, ExitCodes.USAGE,
                "evojoint: --formats must list png and/or svg, separated by commas, got 'png,gif'"},
            {new Object[] {"report", sweep, "--fig5-cells", "-1"}, ExitCodes.USAGE,
                "evojoint: --fig5-cells must be at least 0, got -1"},
            {new Object[] {"report", sweep, "--baseline", dir.resolve("missing")}, ExitCodes.BAD_INPUT,
                "evojoint: " + dir.resolve("missing") + ": does not exist"},
            {new Object[] {"report", sweep, "--baseline", sweep}, ExitCodes.BAD_INPUT,
                "evojoint: " + sweep + ": the sweep varies no family (no labelled entry), so its cells cannot be"
                    + " paired joint by joint; --baseline compares two sweeps over one family"},
        };
        for (Object[] c : cases) {
            CliRun r = CliRun.of((Object[]) c[0]);
            assertThat(r.exitCode()).as(r.err()).isEqualTo(c[1]);
            assertThat(r.errLines()).as(r.err()).hasSize(1);
            assertThat(r.err()).startsWith((String) c[2]).doesNotContain("Exception");
        }
        for (Path p : List.of(pending, damaged)) {
            assertThat(p.resolve("report")).doesNotExist();
        }
        assertThat(Files.readString(file)).isEqualTo("not a directory");
    }
}
