package org.evojoint.gui.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

/** Where a new run goes when the user has not said: a directory named after its configuration that is free. */
public final class RunDirectories {

    private RunDirectories() {
    }

    /**
     * A directory for a new run of a configuration named {@code name} under {@code parent}: {@code parent/name},
     * or {@code parent/name-2}, {@code -3}, ..., the first that does not exist or is an empty directory (as
     * {@code evojoint evolve} without {@code --force} wants); {@code run} stands for a blank name, and characters
     * other than letters, digits, '.', '_' and '-' become '-'.
     */
    public static Path suggest(Path parent, String name) {
        String base = name == null || name.isBlank() ? "run" : name.strip().replaceAll("[^A-Za-z0-9._-]+", "-");
        Path dir = parent.resolve(base);
        for (int i = 2; !isFree(dir); i++) {
            dir = parent.resolve(base + "-" + i);
        }
        return dir;
    }

    private static boolean isFree(Path dir) {
        if (!Files.exists(dir)) {
            return true;
        }
        if (!Files.isDirectory(dir)) {
            return false;
        }
        try (Stream<Path> entries = Files.list(dir)) {
            return entries.findAny().isEmpty();
        } catch (IOException e) {
            return false; // unreadable: not one to offer
        }
    }
}
