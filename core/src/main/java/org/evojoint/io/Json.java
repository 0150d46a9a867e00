package org.evojoint.io;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;

/**
 * The project's JSON conventions: strict reading (duplicate keys, trailing content and non-finite numbers are
 * errors), pretty-printed writing, doubles written in full precision ({@code Double.toString}, which reads
 * back to the same bits).
 */
public final class Json {

    private static final ObjectMapper MAPPER = JsonMapper.builder()
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .disable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .enable(SerializationFeature.INDENT_OUTPUT)
            .build();

    private Json() {
    }

    public static ObjectMapper mapper() {
        return MAPPER;
    }

    /** Reads a JSON document, turning every failure into a one-line {@link InputFileException}. */
    public static JsonNode readTree(Path path) {
        String text = TextInput.read(path, r -> {
            java.io.StringWriter w = new java.io.StringWriter();
            r.transferTo(w);
            return w.toString();
        });
        if (text.startsWith("\uFEFF")) {
            text = text.substring(1); // a byte-order mark some editors write
        }
        try {
            return parse(text);
        } catch (JsonProcessingException e) {
            throw new InputFileException(path, describe(e));
        }
    }

    public static JsonNode parse(String text) throws JsonProcessingException {
        if (text.isBlank()) {
            throw new com.fasterxml.jackson.core.JsonParseException((JsonParser) null, "the document is empty");
        }
        JsonNode n = MAPPER.readTree(text);
        if (n == null || n.isMissingNode()) {
            throw new com.fasterxml.jackson.core.JsonParseException((JsonParser) null, "the document is empty");
        }
        return n;
    }

    /** "malformed JSON at line L, column C: reason", one line. */
    public static String describe(JsonProcessingException e) {
        String reason = e.getOriginalMessage();
        if (reason == null) {
            reason = "unreadable";
        }
        reason = reason.replaceAll("\\s+", " ").trim();
        Matcher nonNumeric = NON_NUMERIC.matcher(reason);
        if (nonNumeric.find()) {
            // Jackson would advise enabling a parser feature; the file is what needs changing
            String key = e.getProcessor() instanceof JsonParser p ? path(p.getParsingContext()) : "";
            reason = "JSON has no NaN or Infinity; " + (key.isEmpty() ? "a value" : key) + " is " + nonNumeric.group(1)
                    + " (write a finite number instead)";
        }
        JsonLocation loc = e.getLocation();
        if (loc != null && loc.getLineNr() > 0) {
            return "malformed JSON at line " + loc.getLineNr() + ", column " + loc.getColumnNr() + ": " + reason;
        }
        return "malformed JSON: " + reason;
    }

    /** Jackson's complaint about NaN, Infinity and their signed forms, which strict JSON does not have. */
    private static final Pattern NON_NUMERIC =
            Pattern.compile("^Non-standard token '([^']*)'.*ALLOW_NON_NUMERIC_NUMBERS");

    /** The dotted key path of the parser's position ({@code training.etaPlus}, {@code vertices[2]}), or "". */
    private static String path(JsonStreamContext ctx) {
        Deque<String> parts = new ArrayDeque<>();
        for (JsonStreamContext c = ctx; c != null && !c.inRoot(); c = c.getParent()) {
            if (c.inObject() && c.getCurrentName() != null) {
                parts.push("." + c.getCurrentName());
            } else if (c.inArray()) {
                parts.push("[" + Math.max(0, c.getCurrentIndex()) + "]");
            }
        }
        String p = String.join("", parts);
        return p.startsWith(".") ? p.substring(1) : p;
    }

    /** Pretty-printed JSON text of {@code node}, ending with a newline. */
    public static String write(JsonNode node) {
        try {
            return MAPPER.writeValueAsString(node) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("cannot serialise JSON", e);
        }
    }
}
