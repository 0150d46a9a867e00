package org.evojoint.family;

import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.io.JsonObjectReader;

/**
 * Reads family specs strictly, as configurations are read: an unknown key, a wrong type or a bad range is an
 * {@link InvalidValueException} naming the key by its full path ({@code vary[0].family.vertices} inside a sweep).
 * Absent keys take {@link FamilySpec#DEFAULT}'s values, so {@code {}} is the default family.
 */
public final class FamilyReader {

    private FamilyReader() {
    }

    /** Reads the family spec file {@code path}. */
    public static FamilySpec read(Path path) {
        return fromJson(JsonObjectReader.root(Json.readTree(path), "a family spec must be a JSON object"));
    }

    /** Parses family spec text. */
    public static FamilySpec parse(String json) {
        try {
            return fromJson(JsonObjectReader.root(Json.parse(json), "a family spec must be a JSON object"));
        } catch (JsonProcessingException e) {
            throw new InvalidValueException("", Json.describe(e));
        }
    }

    /** The spec held by the object {@code s}; problems name {@code s}'s keys by their full paths. */
    public static FamilySpec fromJson(JsonObjectReader s) {
        FamilySpec d = FamilySpec.DEFAULT;
        long seed = s.integer("seed", d.seed());
        int polygons = s.int32("polygons", d.polygons());
        int[] vertices = intPair(s, "vertices", d.minVertices(), d.maxVertices());
        double[] boundary = pair(s, "boundaryDeg", d.minBoundaryDeg(), d.maxBoundaryDeg());
        double convexShare = s.number("convexShare", d.convexShare());
        double minGap = s.number("minGapDeg", d.minGapDeg());
        int cones = s.int32("cones", d.cones());
        double[] cone = pair(s, "coneRadiusDeg", d.minConeDeg(), d.maxConeDeg());
        List<FamilySpec.Alignment> alignments = s.choices("alignments", FamilySpec.Alignment.class);
        double offShare = s.number("offCenterShare", d.offCenterShare());
        double[] off = pair(s, "offCenter", d.minOffCenter(), d.maxOffCenter());
        s.finish();
        try {
            return new FamilySpec(seed, polygons, vertices[0], vertices[1], boundary[0], boundary[1], convexShare,
                    minGap, cones, cone[0], cone[1], alignments == null ? d.alignments() : alignments, offShare,
                    off[0], off[1]);
        } catch (InvalidValueException e) {
            throw s.fail(e.key(), e.problem());
        }
    }

    private static double[] pair(JsonObjectReader s, String key, double lo, double hi) {
        List<JsonNode> v = twoElements(s, key, "numbers");
        if (v == null) {
            return new double[] {lo, hi};
        }
        return new double[] {JsonObjectReader.number(v.get(0), s.path(key) + "[0]"),
            JsonObjectReader.number(v.get(1), s.path(key) + "[1]")};
    }

    private static int[] intPair(JsonObjectReader s, String key, int lo, int hi) {
        List<JsonNode> v = twoElements(s, key, "integers");
        if (v == null) {
            return new int[] {lo, hi};
        }
        return new int[] {JsonObjectReader.int32(v.get(0), s.path(key) + "[0]"),
            JsonObjectReader.int32(v.get(1), s.path(key) + "[1]")};
    }

    private static List<JsonNode> twoElements(JsonObjectReader s, String key, String what) {
        List<JsonNode> v = s.array(key);
        if (v != null && v.size() != 2) {
            throw s.fail(key, "must be [min, max], two " + what + ", got " + v.size() + " elements");
        }
        return v;
    }
}
