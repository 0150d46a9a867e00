package org.evojoint.gui.common;

import java.io.UncheckedIOException;

import org.evojoint.experiment.RunDirectory;
import org.evojoint.io.InputException;

/**
 * A failure as one line, worded as the command line words it (without its {@code evojoint: } prefix): bad input
 * ({@link InputException}, which covers configuration keys, files and constraints), a run directory that is not
 * empty or is locked by another run, and I/O errors by their own message, anything else as an internal error naming the exception.
 */
public final class ErrorMessages {

    private ErrorMessages() {
    }

    /** The one-line message for {@code t}. */
    public static String of(Throwable t) {
        if (outOfMemory(t)) {
            return "out of memory (the JVM has " + Runtime.getRuntime().maxMemory() / (1024 * 1024)
                    + " MB); give it more with EVOJOINT_JAVA_OPTS=-Xmx4g";
        }
        if ((t instanceof InputException || t instanceof UncheckedIOException || t instanceof RunDirectory.NotEmptyException
                || t instanceof RunDirectory.LockedException) && t.getMessage() != null) {
            return oneLine(t.getMessage());
        }
        return "internal error: " + oneLine(t.toString());
    }

    private static boolean outOfMemory(Throwable t) {
        for (int depth = 0; t != null && depth < 20; t = t.getCause(), depth++) {
            if (t instanceof OutOfMemoryError) {
                return true;
            }
        }
        return false;
    }

    /** Line breaks (and the blanks around them) become single spaces. */
    static String oneLine(String s) {
        return s.strip().replaceAll("\\s*\\R\\s*", " ");
    }
}
