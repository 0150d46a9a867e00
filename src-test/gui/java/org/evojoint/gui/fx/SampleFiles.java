package org.evojoint.gui.fx;

import java.nio.file.Files;
import java.nio.file.Path;

/** The repository's samples/ directory, found from the working directory of a test run (the module or the root). */
public final class SampleFiles {

    private SampleFiles() {
    }

    /** {@code samples/name}. */
    public static Path file(String name) {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isDirectory(p.resolve("samples")) && Files.exists(p.resolve("pom.xml"))) {
                return p.resolve("samples").resolve(name);
            }
        }
        throw new IllegalStateException("no samples/ above " + Path.of("").toAbsolutePath());
    }
}
