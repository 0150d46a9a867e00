package org.evojoint.gui;

import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.logging.Level;
import java.util.logging.Logger;

import org.evojoint.gui.app.EvojointApp;

/**
 * The jar's entry point. A plain class rather than the {@code Application} subclass: launched from a fat jar
 * (JavaFX on the class path, not the module path), an {@code Application} main class is refused with "JavaFX
 * runtime components are missing", while a plain class that hands over to it starts normally. It checks the
 * arguments and the display first, so that a mistake is one line on stderr rather than a toolkit's stack trace.
 */
public final class Main {

    /** Exit codes, as the command line's: 2 a usage error, 3 a path that does not exist, 1 no display. */
    static final int OK = 0, NO_DISPLAY = 1, USAGE = 2, BAD_INPUT = 3;

    static final String USAGE_TEXT = """
            Usage: evojoint gui [RUN_DIR | CONFIG.json | NET.json]
            Opens the desktop application: configure, run and watch evolutions, see the corrections in 3D.
            With a path it opens it, told by its content: a run directory (of evojoint evolve or of the window),
            a run configuration (samples/*.json) or a net file (best-net.json, samples/nets/*.net.json).
              -h, --help   show this help and exit
            The window needs a display (DISPLAY); on a machine without one run it under xvfb-run.
            JVM options go in EVOJOINT_JAVA_OPTS (default -Dprism.forceGPU=true, see docs/gui.md).""";

    /** Held so that its level stays set (loggers are weakly referenced). */
    private static final Logger QUIET_TOOLKIT_LOG = Logger.getLogger("javafx");

    private Main() {
    }

    /** {@code evojoint gui [RUN_DIR | CONFIG.json | NET.json]}. */
    public static void main(String[] args) {
        int code = check(args, System.out, System.err);
        if (code >= 0) {
            System.exit(code);
        }
        // From a fat jar JavaFX is on the class path, which it supports but warns about at every start ("Unsupported
        // JavaFX configuration: classes were loaded from 'unnamed module'"): a line that only worries a user.
        QUIET_TOOLKIT_LOG.setLevel(Level.SEVERE);
        try {
            EvojointApp.main(args);
        } catch (RuntimeException e) { // the toolkit could not start (a display that refuses the connection, ...)
            System.err.println("evojoint gui: cannot open the window: " + (e.getMessage() != null ? e.getMessage()
                    : e.toString()).strip().replaceAll("\\s*\\R\\s*", " "));
            System.exit(NO_DISPLAY);
        }
    }

    /** The exit code when the window must not open (help, a bad argument, no display), or -1 to open it. */
    static int check(String[] args, PrintStream out, PrintStream err) {
        if (args.length == 1 && (args[0].equals("--help") || args[0].equals("-h"))) {
            out.println(USAGE_TEXT);
            return OK;
        }
        if (args.length > 1 || (args.length == 1 && args[0].startsWith("-"))) {
            err.println("evojoint gui: " + (args.length > 1 ? "give at most one path" : "unknown option " + args[0])
                    + " (see evojoint gui --help)");
            return USAGE;
        }
        if (args.length == 1 && !Files.exists(Path.of(args[0]))) {
            err.println("evojoint gui: " + args[0] + " does not exist");
            return BAD_INPUT;
        }
        if (needsDisplay() && blank(System.getenv("DISPLAY")) && blank(System.getenv("WAYLAND_DISPLAY"))) {
            err.println("evojoint gui: there is no display to open the window on (DISPLAY is not set);"
                    + " run it in a desktop session, or under xvfb-run");
            return NO_DISPLAY;
        }
        return -1;
    }

    /** Linux and the other X11 systems need DISPLAY; macOS, Windows and the headless Monocle platform do not. */
    private static boolean needsDisplay() {
        String os = System.getProperty("os.name", "").toLowerCase();
        boolean x11 = !os.contains("win") && !os.contains("mac");
        return x11 && !"Monocle".equalsIgnoreCase(System.getProperty("glass.platform", ""));
    }

    private static boolean blank(String s) {
        return s == null || s.isBlank();
    }
}
