package org.evojoint.sweep;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

/** Sweeps that run in a second or two, and the content of sweep directories for byte-for-byte comparisons. */
final class TinySweeps {

    private TinySweeps() {
    }

    /** Two radii times two repeats: 4 cells of 3 small generations. */
    static final String TINY = """
            {"format": "evojoint-sweep", "version": 1, "name": "t",
             "base": {"constraint": {"type": "cone", "radiusDeg": 20},
                      "dataset": {"train": 40, "validation": 20, "test": 20},
                      "evolution": {"population": 4, "generations": 3, "maxHidden": 3},
                      "training": {"maxEpochs": 10}},
             "vary": [{"key": "constraint.radiusDeg", "values": [20, 40]}],
             "repeats": 2, "seed": 3}
            """;

    static Sweep tiny() {
        return Sweep.of(SweepReader.parse(TINY, null));
    }

    /** Every file under {@code dir} outside {@code local/}, by relative path, with its bytes as text. */
    static Map<String, String> content(Path dir) {
        Map<String, String> out = new TreeMap<>();
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : (Iterable<Path>) s::iterator) {
                String rel = dir.relativize(p).toString();
                if (Files.isRegularFile(p) && !rel.startsWith(SweepRun.LOCAL + "/")) {
                    out.put(rel, new String(Files.readAllBytes(p), java.nio.charset.StandardCharsets.ISO_8859_1));
                }
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out;
    }
}
