package org.evojoint.cli.report;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import javax.imageio.ImageIO;

import org.evojoint.io.AtomicFiles;
import org.evojoint.io.OutputPathException;
import org.evojoint.report.Figure;
import org.evojoint.report.Report;
import org.evojoint.report.Table;
import org.jfree.chart.JFreeChart;
import org.jfree.svg.SVGGraphics2D;

/**
 * The files of a {@link Report}: every table as {@code ID.csv} (and in {@code index.md}), every figure as
 * {@code ID.png} and/or {@code ID.svg} with its data as {@code ID.csv}, and {@code index.md}. Everything is
 * rendered in memory first, so that a failure leaves nothing written; then each file is written atomically.
 *
 * <p>Charts are drawn by JFreeChart, headless: PNG through {@link ImageIO}, SVG through JFreeSVG's
 * {@link SVGGraphics2D} (a Graphics2D that writes SVG elements, so the SVG is the same drawing as the PNG, text
 * as text). JFreeSVG names its clip paths with a prefix that defaults to the clock; it is set to the figure's id
 * here, which makes the SVG deterministic.
 */
public final class ReportFiles {

    /** The image formats a report can be drawn in. */
    public static final List<String> FORMATS = List.of("png", "svg");
    /** Every chart's size in pixels. */
    public static final int WIDTH = 960, HEIGHT = 600;
    public static final String INDEX = "index.md";

    private ReportFiles() {
    }

    /** The report's files by name, in writing order ({@code index.md} last). {@code formats}: of {@link #FORMATS}. */
    public static Map<String, byte[]> render(Report report, List<String> formats) {
        Map<String, byte[]> files = new LinkedHashMap<>();
        for (Table t : report.tables()) {
            files.put(t.id() + ".csv", utf8(t.toCsv()));
        }
        for (Figure f : report.figures()) {
            files.put(f.id() + ".csv", utf8(f.toCsv()));
            JFreeChart chart = Charts.chart(f);
            for (String fmt : formats) {
                files.put(f.id() + "." + fmt, fmt.equals("png") ? png(chart) : svg(chart, f.id()));
            }
        }
        files.put(INDEX, utf8(report.index(formats)));
        return files;
    }

    /**
     * Writes {@code files} into the directory {@code out} (created if missing), each atomically, replacing files
     * of the same names and leaving others alone.
     *
     * @throws OutputPathException when {@code out} is not a directory or cannot be created or written
     */
    public static void write(Map<String, byte[]> files, Path out) {
        checkDirectory(out);
        try {
            Files.createDirectories(out);
        } catch (IOException e) {
            throw new OutputPathException(out, "cannot be created: " + reason(e));
        }
        for (Map.Entry<String, byte[]> f : files.entrySet()) {
            try {
                AtomicFiles.write(out.resolve(f.getKey()), o -> o.write(f.getValue()));
            } catch (UncheckedIOException e) {
                throw new OutputPathException(out, "cannot be written: " + reason(e.getCause()));
            }
        }
    }

    /** Refuses an {@code out} that exists and is no directory, or lies below a file. */
    public static void checkDirectory(Path out) {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new OutputPathException(out, "is a file, not a directory; give a directory for the report");
        }
        AtomicFiles.checkCreatable(out, out);
    }

    private static String reason(Throwable e) {
        if (e instanceof java.nio.file.AccessDeniedException) {
            return "permission denied";
        }
        if (e instanceof java.nio.file.FileSystemException fs && fs.getReason() != null) {
            return fs.getReason();
        }
        return e == null ? "unknown reason" : String.valueOf(e.getMessage());
    }

    static byte[] png(JFreeChart chart) {
        BufferedImage image = chart.createBufferedImage(WIDTH, HEIGHT);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(image, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // a memory stream does not fail
        }
        return out.toByteArray();
    }

    static byte[] svg(JFreeChart chart, String id) {
        SVGGraphics2D g = new SVGGraphics2D(WIDTH, HEIGHT);
        g.setDefsKeyPrefix(id + "-");
        chart.draw(g, Charts.area(WIDTH, HEIGHT));
        return utf8(g.getSVGDocument());
    }

    private static byte[] utf8(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }
}
