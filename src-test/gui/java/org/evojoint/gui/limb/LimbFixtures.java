package org.evojoint.gui.limb;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import javafx.scene.image.Image;
import javafx.scene.image.PixelReader;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.netfile.NetFile;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.UiThread;
import org.evojoint.gui.shown.ShownDataset;
import org.evojoint.gui.shown.ShownNet;
import org.evojoint.gui.workspace.Workspace;

/** The bundled samples as the 3D views' tests show them, and PNG snapshots for looking at what they drew. */
public final class LimbFixtures {

    private LimbFixtures() {
    }

    /** The repository's samples/ directory, found from the working directory upwards. */
    public static Path samples() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isDirectory(p.resolve("samples")) && Files.exists(p.resolve("pom.xml"))) {
                return p.resolve("samples");
            }
        }
        throw new IllegalStateException("no samples/ above " + Path.of("").toAbsolutePath());
    }

    /** A workspace with inline work whose net and dataset are the sample {@code name}'s (for example "regular-cone-20"). */
    public static Workspace workspace(String name, boolean withNet, boolean withData) {
        Workspace w = new Workspace(UiThread.sameThread(), Background.inline());
        if (withNet) {
            w.netProperty().set(net(name));
        }
        if (withData) {
            w.datasetProperty().set(dataset(name));
        }
        return w;
    }

    public static ShownNet net(String name) {
        Path p = samples().resolve("nets/" + name + ".net.json");
        return new ShownNet(NetFile.read(p), p.getFileName().toString(), p);
    }

    public static ShownDataset dataset(String name) {
        RunConfig c = ConfigReader.read(samples().resolve(name + ".json"));
        return new ShownDataset(DatasetGenerator.generate(c.joint(), c.dataset()), c.joint(), name + ".json");
    }

    /** Writes {@code img} as a PNG (for a person to look at; tests assert on pixels, not on files). */
    public static void png(Image img, Path out) {
        int w = (int) img.getWidth(), h = (int) img.getHeight();
        BufferedImage b = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        PixelReader r = img.getPixelReader();
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                b.setRGB(x, y, r.getArgb(x, y));
            }
        }
        try {
            Files.createDirectories(out.toAbsolutePath().getParent());
            ImageIO.write(b, "png", out.toFile());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
