package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A real out-of-memory error, in a JVM of its own with a small heap: one line of advice, exit code 6. */
class CliOutOfMemoryTest {

    @Test
    void datasetTooLargeForTheHeapSaysHowToGiveItMore(@TempDir Path dir) throws Exception {
        Path config = CliRun.write(dir, "huge.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": 10000000, \"validation\": 10000000, \"test\": 10000000}}");
        Path java = Path.of(System.getProperty("java.home"), "bin", "java");
        Process p = new ProcessBuilder(List.of(java.toString(), "-Xmx32m", "-cp", System.getProperty("java.class.path"),
                Main.class.getName(), "dataset", config.toString(), "--out", dir.resolve("huge.csv").toString()))
                .redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).as("finished").isTrue();
        String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);

        assertThat(p.exitValue()).as(err).isEqualTo(ExitCodes.OUT_OF_MEMORY);
        assertThat(err).matches("evojoint: out of memory \\(the JVM has [0-9.]+ MB\\); give it more with"
                + " EVOJOINT_JAVA_OPTS=-Xmx4g\\R");
        assertThat(dir.resolve("huge.csv")).doesNotExist();
    }
}
