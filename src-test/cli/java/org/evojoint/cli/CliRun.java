package org.evojoint.cli;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** One in-process run of the command line: its exit code and what it printed. */
record CliRun(int exitCode, String out, String err) {

    static CliRun of(Object... args) {
        StringWriter out = new StringWriter(), err = new StringWriter();
        String[] a = new String[args.length];
        for (int i = 0; i < args.length; i++) {
            a[i] = args[i].toString();
        }
        int code = Cli.run(new PrintWriter(out), new PrintWriter(err), a);
        return new CliRun(code, out.toString(), err.toString());
    }

    List<String> errLines() {
        return err.lines().toList();
    }

    /** A bundled sample configuration, found from the module directory Maven runs the tests in. */
    /** Writes {@code content} to {@code dir/name} (test fixtures). */
    static Path write(Path dir, String name, String content) {
        try {
            return java.nio.file.Files.writeString(dir.resolve(name), content);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    static Path sample(String name) {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            Path s = p.resolve("samples").resolve(name);
            if (Files.exists(s) && Files.exists(p.resolve("pom.xml"))) {
                return s;
            }
        }
        throw new IllegalStateException("no samples/" + name + " above " + Path.of("").toAbsolutePath());
    }

    static final String REGULAR = "regular-cone-20.json";
    static final String IRREGULAR = "irregular-shoulder.json";
}
