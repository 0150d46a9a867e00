package org.evojoint.gui.fx;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import javafx.scene.image.Image;
import javafx.scene.image.PixelReader;

/**
 * Saves snapshots of views as PNG files when the system property {@code evojoint.screenshots} names a directory
 * (run the view tests with {@code -Devojoint.screenshots=/tmp/shots} to look at them; give an absolute path, the tests run in gui/); otherwise does nothing.
 */
public final class PngSnapshots {

    private PngSnapshots() {
    }

    /** Writes {@code image} to {@code name}.png in the screenshot directory, if one is set. */
    public static void save(Image image, String name) {
        String dir = System.getProperty("evojoint.screenshots");
        if (dir == null || dir.isBlank()) {
            return;
        }
        int w = (int) image.getWidth(), h = (int) image.getHeight();
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        PixelReader r = image.getPixelReader();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                out.setRGB(x, y, r.getArgb(x, y));
            }
        }
        try {
            Files.createDirectories(Path.of(dir));
            ImageIO.write(out, "png", Path.of(dir, name + ".png").toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
