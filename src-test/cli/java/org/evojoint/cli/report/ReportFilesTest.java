package org.evojoint.cli.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;

import org.evojoint.report.Figure;
import org.evojoint.report.Report;
import org.evojoint.report.Table;
import org.junit.jupiter.api.Test;

/** The report's files from a hand-made report: names, a reference series drawn apart, determinism. */
class ReportFilesTest {

    static {
        System.setProperty("java.awt.headless", "true"); // as evojoint report runs
    }

    static final Figure FIGURE = new Figure("fig1", "A figure", "What it shows.", Figure.Axis.linear("x label"),
            Figure.Axis.log("y label"), Figure.Axis.linear("y2 label"), List.of(
                    new Figure.Series("ours", false, Figure.Style.LINE, List.of(new Figure.Point(1, 1e-3, 2e-3, "a"),
                            Figure.Point.of(2, 2e-3))),
                    new Figure.Series("theirs", false, Figure.Style.SCATTER, List.of(Figure.Point.of(1, 3e-3)), true),
                    new Figure.Series("count", true, Figure.Style.LINE, List.of(Figure.Point.of(1, 5)))),
            List.of(new Figure.Marker(1.5, "edge")));
    static final Report REPORT = new Report("A report", "Intro.", 1, 2, List.of(new Table("t1", "A table", "",
            List.of("a"), List.of(List.of(Table.number(1.5))))), List.of(FIGURE));

    @Test
    void aLinearAxisWhoseValuesAreAllOneGetsARangeOfItsOwn() {
        Figure flat = new Figure("flat", "Flat", "All zero.", Figure.Axis.linear("x"), Figure.Axis.linear("angle"),
                null, List.of(new Figure.Series("zero", false, Figure.Style.LINE, List.of(Figure.Point.of(10, 0),
                        Figure.Point.of(20, 0)))), List.of());
        org.jfree.data.Range r = Charts.chart(flat).getXYPlot().getRangeAxis().getRange();
        assertThat(r.getLowerBound()).isEqualTo(-1);
        assertThat(r.getUpperBound()).isEqualTo(1);
        // a varying axis keeps JFreeChart's own range about its data
        org.jfree.data.Range x = Charts.chart(flat).getXYPlot().getDomainAxis().getRange();
        assertThat(x.getLowerBound()).isLessThan(10).isGreaterThan(9);
        assertThat(x.getUpperBound()).isGreaterThan(20).isLessThan(21);
    }

    @Test
    void aCategoricalAxisNamesItsPositionsAndTheLevelsAreInRange() {
        Figure f = new Figure("cats", "Categories", "Per joint.", Figure.Axis.categorical("joint",
                List.of("p01-a", "c01-b")), Figure.Axis.linear("error"), null, List.of(new Figure.Series("cones",
                false, Figure.Style.SCATTER, List.of(new Figure.Point(1, 0.4, 0.05, ""))), new Figure.Series(
                "polygons", false, Figure.Style.SCATTER, List.of(Figure.Point.of(0, 0.3)))), List.of(),
                List.of(new Figure.Level(0.01, "target, cones"), new Figure.Level(0.022, "target, polygons")));
        org.jfree.chart.plot.XYPlot plot = Charts.chart(f).getXYPlot();
        assertThat(plot.getDomainAxis()).isInstanceOf(org.jfree.chart.axis.SymbolAxis.class);
        assertThat(plot.getRangeAxis().getRange().contains(0.01)).isTrue();
        assertThat(plot.getRangeAxis().getLowerBound()).isGreaterThanOrEqualTo(0);
        String svg = text(ReportFiles.render(new Report("R", "", 1, 1, List.of(), List.of(f)), List.of("svg")),
                "cats.svg");
        assertThat(svg).contains(">p01-a<", ">c01-b<", ">target, cones<", ">target, polygons<", ">cones<",
                ">polygons<");
        assertThat(f.toCsv()).endsWith("marker,y,,0.01,,\"target, cones\"\nmarker,y,,0.022,,\"target, polygons\"\n"
                + "category,x,0.0,,,p01-a\ncategory,x,1.0,,,c01-b\n");
    }

    @Test
    void aTableAndAFigureOfOneIdAreRefused() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> new Report("R", "", 1, 1, List.of(new Table(
                "fig1", "T", "", List.of("a"), List.of())), List.of(FIGURE)))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("fig1");
    }

    @Test
    void everyFileOnceAndTheIndexLast() {
        Map<String, byte[]> files = ReportFiles.render(REPORT, List.of("png", "svg"));
        assertThat(files.keySet()).containsExactly("t1.csv", "t1.md", "fig1.csv", "fig1.png", "fig1.svg", "fig1.md",
                "index.md");
        assertThat(text(files, "fig1.csv")).isEqualTo("series,axis,x,y,y_error,label\n"
                + "ours,y,1.0,0.001,0.002,a\nours,y,2.0,0.002,,\npaper: theirs,y,1.0,0.003,,\ncount,y2,1.0,5.0,,\n"
                + "marker,x,1.5,,,edge\n");
        assertThat(text(files, "index.md")).isEqualTo("# A report\n\nIntro.\n\n## Tables\n\n### A table\n\n| a |\n"
                + "|---|\n| 1.5 |\n\nData: [t1.csv](t1.csv)\n\n## Figures\n\n### A figure\n\n![A figure](fig1.png)\n\n"
                + "What it shows.\n\nFiles: [PNG](fig1.png) [SVG](fig1.svg) [data (CSV)](fig1.csv)\n");
    }

    @Test
    void theReferenceSeriesIsDrawnApartAndEveryLabelIsText() throws Exception {
        Map<String, byte[]> files = ReportFiles.render(REPORT, List.of("png", "svg"));
        String svg = text(files, "fig1.svg");
        assertThat(svg).contains(">paper: theirs<", ">ours<", ">count<", ">x label<", ">y label<", ">y2 label<",
                ">edge<", ">a<").contains("rgb(85,85,85)");
        BufferedImage png = ImageIO.read(new ByteArrayInputStream(files.get("fig1.png")));
        assertThat(png.getWidth()).isEqualTo(ReportFiles.WIDTH);
        assertThat(png.getHeight()).isEqualTo(ReportFiles.HEIGHT);
    }

    @Test
    void theSameReportGivesTheSameBytes() {
        Map<String, byte[]> a = ReportFiles.render(REPORT, List.of("png", "svg"));
        Map<String, byte[]> b = ReportFiles.render(REPORT, List.of("png", "svg"));
        a.forEach((name, bytes) -> assertThat(b.get(name)).as(name).isEqualTo(bytes));
        assertThat(text(a, "fig1.svg")).contains("id='fig1-clip-0'").doesNotContainPattern("id='_\\d");
    }

    @Test
    void coordinatesAreWrittenToHundredths() {
        assertThat(ReportFiles.hundredths(707.0036860319577)).isEqualTo("707.0");
        assertThat(ReportFiles.hundredths(481.75021130413825)).isEqualTo("481.75");
        assertThat(ReportFiles.hundredths(-311.7548828125)).isEqualTo("-311.75");
    }

    static String text(Map<String, byte[]> files, String name) {
        return new String(files.get(name), StandardCharsets.UTF_8);
    }
}
