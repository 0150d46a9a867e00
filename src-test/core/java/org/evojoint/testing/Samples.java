package org.evojoint.testing;

import java.nio.file.Files;
import java.nio.file.Path;

/** The configuration files bundled in the repository's {@code samples/} directory. */
public final class Samples {

    public static final String REGULAR = "regular-cone-20.json";
    public static final String IRREGULAR = "irregular-shoulder.json";
    public static final String IRREGULAR_3_LAYERS = "irregular-shoulder-3-layers.json";

    private Samples() {
    }

    /** {@code samples/} of the checkout, found from the module directory Maven runs the tests in. */
    public static Path dir() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            Path s = p.resolve("samples");
            if (Files.isDirectory(s) && Files.exists(p.resolve("pom.xml"))) {
                return s;
            }
        }
        throw new IllegalStateException("no samples/ directory above " + Path.of("").toAbsolutePath());
    }

    public static Path file(String name) {
        return dir().resolve(name);
    }
}
