package org.evojoint.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;

/**
 * {@code evojoint gui}'s entry point as a real process (the test class path, {@link Main}): help, and the mistakes
 * that must be one line on stderr with a non-zero exit before any window opens.
 */
class LauncherTest {

    record Result(int code, String out, String err) {
    }

    private static Result run(boolean display, String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        if (!display) {
            pb.environment().remove("DISPLAY");
            pb.environment().remove("WAYLAND_DISPLAY");
        }
        Process p = pb.start();
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return new Result(p.exitValue(), new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8),
                new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8));
    }

    @Test
    void helpSaysTheUsageAndExitsZero() throws Exception {
        Result r = run(false, "--help");
        assertThat(r.code()).isZero();
        assertThat(r.out()).startsWith("Usage: evojoint gui [RUN_DIR | CONFIG.json | NET.json]");
        assertThat(r.err()).isEmpty();
    }

    @Test
    void aMissingPathIsOneLineAndExitsThree() throws Exception {
        Result r = run(true, "no/such/run");
        assertThat(r.code()).isEqualTo(3);
        assertThat(r.err()).isEqualTo("evojoint gui: no/such/run does not exist" + System.lineSeparator());
        assertThat(r.out()).isEmpty();
    }

    @Test
    void withoutADisplayItSaysSoInOneLine() throws Exception {
        Result r = run(false);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.err().strip()).startsWith("evojoint gui: there is no display").doesNotContain("\n")
                .doesNotContain("Exception");
    }

    @Test
    void usageMistakesExitTwo() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        PrintStream o = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        assertThat(Main.check(new String[] {"a", "b"}, o, e)).isEqualTo(2);
        assertThat(Main.check(new String[] {"--fullscreen"}, o, e)).isEqualTo(2);
        String nl = System.lineSeparator();
        assertThat(err.toString(StandardCharsets.UTF_8)).isEqualTo(
                "evojoint gui: give at most one path (see evojoint gui --help)" + nl
                        + "evojoint gui: unknown option --fullscreen (see evojoint gui --help)" + nl);
    }
}
