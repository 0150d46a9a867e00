package org.evojoint.gui.app;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.io.AtomicFiles;
import org.evojoint.io.Json;

/**
 * The files and run directories opened lately, most recent first, kept in a small JSON file
 * ({@code {"recent": ["/abs/path", ...]}}) so that File, Recent files survives a restart. Entries that no longer
 * exist are dropped whenever the list is read. A store that cannot be read (damaged, or written by hand) counts as
 * empty: losing the list is better than refusing to start.
 */
public final class RecentFiles {

    /** How many entries are kept. */
    public static final int LIMIT = 10;

    private final Path store;

    /** A list kept in {@code store} (created, with its directory, on the first {@link #add}). */
    public RecentFiles(Path store) {
        if (store == null) {
            throw new IllegalArgumentException("recent files need a file to keep them in");
        }
        this.store = store;
    }

    /** {@code $XDG_CONFIG_HOME/evojoint/recent.json}, or {@code ~/.config/evojoint/recent.json} without it. */
    public static Path defaultStore() {
        String xdg = System.getenv("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() ? Path.of(xdg) : Path.of(System.getProperty("user.home"), ".config");
        return base.resolve("evojoint").resolve("recent.json");
    }

    public Path store() {
        return store;
    }

    /** The entries that still exist, most recent first. */
    public List<Path> list() {
        List<Path> out = new ArrayList<>();
        if (!Files.isRegularFile(store)) {
            return out;
        }
        JsonNode root;
        try {
            root = Json.readTree(store);
        } catch (RuntimeException e) {
            return out;
        }
        for (JsonNode n : root.path("recent")) {
            if (n.isTextual()) {
                Path p = Path.of(n.asText());
                if (Files.exists(p) && !out.contains(p) && out.size() < LIMIT) {
                    out.add(p);
                }
            }
        }
        return out;
    }

    /**
     * Puts {@code path} (made absolute) first and writes the list atomically.
     *
     * @return the new list
     * @throws RuntimeException (an I/O or output-path exception with a one-line message) if the store cannot be written
     */
    public List<Path> add(Path path) {
        Path abs = path.toAbsolutePath().normalize();
        List<Path> entries = list();
        entries.remove(abs);
        entries.add(0, abs);
        while (entries.size() > LIMIT) {
            entries.remove(entries.size() - 1);
        }
        ObjectNode root = JsonNodeFactory.instance.objectNode();
        ArrayNode recent = root.putArray("recent");
        entries.forEach(p -> recent.add(p.toString()));
        AtomicFiles.writeString(store, Json.write(root));
        return entries;
    }
}
