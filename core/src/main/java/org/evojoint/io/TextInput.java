package org.evojoint.io;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.MalformedInputException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;

/** Reading a UTF-8 text input file with every failure turned into a one-line {@link InputFileException}. */
public final class TextInput {

    /** Reads the file's lines; may throw {@link InputFileException} itself for malformed content. */
    @FunctionalInterface
    public interface Body<T> {
        T read(BufferedReader lines) throws IOException;
    }

    private TextInput() {
    }

    public static <T> T read(Path path, Body<T> body) {
        try (BufferedReader r = Files.newBufferedReader(path, StandardCharsets.UTF_8)) {
            return body.read(r);
        } catch (IOException e) {
            throw failure(path, e);
        }
    }

    /** The file opened for reading line by line, for readers that stream; failures as {@link #failure}. */
    public static BufferedReader open(Path path) {
        try {
            return Files.newBufferedReader(path, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw failure(path, e);
        }
    }

    /** The one-line error for a failure to read {@code path}. */
    public static InputFileException failure(Path path, IOException e) {
        if (e instanceof NoSuchFileException) {
            return new InputFileException(path, "no such file");
        }
        if (e instanceof AccessDeniedException) {
            return new InputFileException(path, "permission denied");
        }
        if (e instanceof MalformedInputException) {
            return new InputFileException(path, "not a UTF-8 text file");
        }
        return new InputFileException(path, Files.isDirectory(path) ? "is a directory, not a file"
                : "cannot read: " + e.getMessage());
    }

    /** The first line without a byte-order mark some editors write, or null for an empty file. */
    public static String header(BufferedReader r) throws IOException {
        String header = r.readLine();
        return header != null && header.startsWith("\uFEFF") ? header.substring(1) : header;
    }

    /** {@code s}, shortened to fit in a one-line message. */
    public static String abbreviate(String s) {
        return s.length() <= 60 ? s : s.substring(0, 57) + "...";
    }
}
