package org.evojoint.gui.app;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;

/** What a path given to File, Open or on the command line is, told by its content rather than its name. */
public enum FileKind {
    /** A directory holding {@code config.json}: a run of {@code evojoint evolve} or of the window. */
    RUN_DIRECTORY,
    /** A run configuration (a JSON object without {@code "format"}). */
    CONFIGURATION,
    /** A net file ({@code "format": "evojoint-net"}, docs/net-format.md). */
    NET;

    /**
     * The kind of {@code path}. Only the shape is checked here; reading it as that kind gives the detailed errors.
     *
     * @throws InputFileException (one line) when it does not exist, is a directory without a configuration, or is
     *                            not a JSON object
     */
    public static FileKind of(Path path) {
        if (Files.isDirectory(path)) {
            if (!Files.isRegularFile(path.resolve("config.json"))) {
                throw new InputFileException(path, "is a directory but not a run directory (it has no config.json)");
            }
            return RUN_DIRECTORY;
        }
        if (!Files.exists(path)) {
            throw new InputFileException(path, "does not exist");
        }
        JsonNode root = Json.readTree(path);
        if (!root.isObject()) {
            throw new InputFileException(path, "is neither a run configuration nor a net file (not a JSON object)");
        }
        return root.has("format") && NetFile.FORMAT.equals(root.get("format").asText()) ? NET : CONFIGURATION;
    }
}
