package org.evojoint.gui.app;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.FileSystemAlreadyExistsException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Stream;

/**
 * The sample configurations offered by File, New from sample: the project's {@code samples/} directory when the
 * application runs from a checkout (its jar or classes sit in {@code gui/target/}), otherwise the copies bundled in
 * the jar (read in place, through the jar's file system), so that the menu is never empty wherever the jar is.
 */
public final class Samples {

    private static final String BUNDLED = "/org/evojoint/gui/samples";

    private Samples() {
    }

    /** The sample configurations, sorted by file name. */
    public static List<Path> find() {
        return projectDirectory().map(root -> root.resolve("samples")).filter(Files::isDirectory)
                .or(Samples::bundled).map(Samples::configurations).orElse(List.of());
    }

    /** The sample configurations in {@code dir} (its {@code *.json} files), sorted by name. */
    public static List<Path> configurations(Path dir) {
        try (Stream<Path> s = Files.list(dir)) {
            return s.filter(p -> p.getFileName().toString().endsWith(".json") && Files.isRegularFile(p))
                    .sorted((a, b) -> a.getFileName().toString().compareTo(b.getFileName().toString())).toList();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot list the samples in " + dir + ": " + e.getMessage(), e);
        }
    }

    /**
     * The checkout this code was built in: two levels above the jar or classes directory ({@code gui/target/...}),
     * if that directory has the project's {@code pom.xml} and {@code gui/} module.
     */
    public static Optional<Path> projectDirectory() {
        try {
            URL location = Samples.class.getProtectionDomain().getCodeSource().getLocation();
            Path code = Path.of(location.toURI()).toAbsolutePath();
            Path root = code.getParent() == null ? null : code.getParent().getParent();
            root = root == null ? null : root.getParent();
            return Optional.ofNullable(root)
                    .filter(r -> Files.isRegularFile(r.resolve("pom.xml")) && Files.isDirectory(r.resolve("gui")));
        } catch (URISyntaxException | RuntimeException e) {
            return Optional.empty(); // no code source (a custom class loader): fall back to the bundled samples
        }
    }

    private static Optional<Path> bundled() {
        URL url = Samples.class.getResource(BUNDLED);
        if (url == null) {
            return Optional.empty();
        }
        try {
            URI uri = url.toURI();
            if ("jar".equals(uri.getScheme())) {
                try {
                    FileSystems.newFileSystem(uri, Map.of());
                } catch (FileSystemAlreadyExistsException e) {
                    // opened by an earlier call: Path.of(uri) finds it
                }
            }
            return Optional.of(Path.of(uri));
        } catch (URISyntaxException | IOException e) {
            return Optional.empty();
        }
    }
}
