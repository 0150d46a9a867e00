package org.evojoint.family;

import java.util.LinkedHashSet;
import java.util.List;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Labeled;

/**
 * What a family of joints is drawn from: how many polygons and cones, their ranges, the limb alignments and how
 * often and how far the constraint's centre sits off the limb's rest direction. Immutable; the constructor checks
 * every range and what the generator can place, with messages naming the key ({@code vertices: ...}).
 * {@link FamilyGenerator#generate} turns a spec into joints; the construction is documented in docs/family.md.
 *
 * @param seed           the family's seed (every joint's stream derives from it)
 * @param polygons       how many spherical polygons
 * @param minVertices    the fewest vertices of a polygon, at least 3
 * @param maxVertices    the most vertices of a polygon
 * @param minBoundaryDeg the nearest any boundary point of a polygon may be to its centre, degrees
 * @param maxBoundaryDeg the farthest any boundary point of a polygon may be from its centre, degrees
 * @param convexShare    the share of the polygons that are convex (the rest are concave), in [0, 1]
 * @param minGapDeg      the smallest angle between neighbouring vertices' azimuths about the centre, degrees
 * @param cones          how many cones
 * @param minConeDeg     the smallest cone radius, degrees
 * @param maxConeDeg     the largest cone radius, degrees (radii are evenly spaced between the two)
 * @param alignments     the limb alignments dealt out to the joints, in turn: {@code X}, {@code Y}, {@code Z} and
 *                       {@code oblique} (a random direction away from every coordinate axis)
 * @param offCenterShare the share of the joints whose constraint centre is off the limb's rest direction
 * @param minOffCenter   the smallest such offset, as a fraction of the centre's distance to the boundary
 * @param maxOffCenter   the largest such offset, a fraction below 1 (so the rest pose stays valid)
 */
public record FamilySpec(long seed, int polygons, int minVertices, int maxVertices, double minBoundaryDeg,
                         double maxBoundaryDeg, double convexShare, double minGapDeg, int cones, double minConeDeg,
                         double maxConeDeg, List<Alignment> alignments, double offCenterShare, double minOffCenter,
                         double maxOffCenter) {

    /** Convex polygons are drawn within this distance of their centre (a convex polygon fits in a hemisphere). */
    public static final double CONVEX_LIMIT_DEG = 85;
    /** The most joints of each kind and the most vertices of a polygon: a family is for sweeps, not for bulk. */
    public static final int MAX_JOINTS = 999, MAX_VERTICES = 64;

    /** The family: 20 polygons of 5 to 16 vertices, 30 to 110 degrees, half convex; 5 cones, 10 to 150. */
    public static final FamilySpec DEFAULT = new FamilySpec(1, 20, 5, 16, 30, 110, 0.5, 10, 5, 10, 150,
            List.of(Alignment.values()), 0.5, 0.25, 0.75);

    /** A limb alignment: a coordinate axis, or a random direction away from all of them. */
    public enum Alignment implements Labeled {
        X("X"), Y("Y"), Z("Z"), OBLIQUE("oblique");

        private final String label;

        Alignment(String label) {
            this.label = label;
        }

        @Override
        public String label() {
            return label;
        }
    }

    public FamilySpec {
        count("polygons", polygons);
        count("cones", cones);
        if (polygons + cones == 0) {
            throw new InvalidValueException("polygons", "a family needs at least one joint: polygons and cones are"
                    + " both 0");
        }
        if (minVertices < 3 || maxVertices < minVertices || maxVertices > MAX_VERTICES) {
            throw new InvalidValueException("vertices", "must be [min, max] with 3 <= min <= max <= " + MAX_VERTICES
                    + ", got [" + minVertices + ", " + maxVertices + "]");
        }
        if (polygons > 0 && convexShare < 1 && minVertices < 4) {
            throw new InvalidValueException("vertices", "a concave polygon needs at least 4 vertices, so the minimum"
                    + " must be at least 4 while convexShare < 1, got " + minVertices);
        }
        range("boundaryDeg", minBoundaryDeg, maxBoundaryDeg);
        range("coneRadiusDeg", minConeDeg, maxConeDeg);
        share("convexShare", convexShare);
        share("offCenterShare", offCenterShare);
        if (!(minGapDeg > 0 && minGapDeg < 180)) {
            throw new InvalidValueException("minGapDeg", "must be in (0, 180), got " + minGapDeg);
        }
        if (polygons > 0 && maxVertices * minGapDeg >= 360) {
            throw new InvalidValueException("minGapDeg", maxVertices + " vertices at least " + minGapDeg
                    + " degrees apart do not fit around a centre (vertices times minGapDeg must stay below 360)");
        }
        if (polygons > 0 && convexShare > 0 && minBoundaryDeg >= CONVEX_LIMIT_DEG) {
            throw new InvalidValueException("boundaryDeg", "convex polygons lie within " + (int) CONVEX_LIMIT_DEG
                    + " degrees of their centre, so boundaryDeg's minimum must be below that while convexShare > 0,"
                    + " got " + minBoundaryDeg);
        }
        if (!(minOffCenter >= 0 && minOffCenter <= maxOffCenter && maxOffCenter < 1)) {
            throw new InvalidValueException("offCenter", "must be [min, max] with 0 <= min <= max < 1 (a fraction of"
                    + " the distance from the centre to the boundary), got [" + minOffCenter + ", " + maxOffCenter
                    + "]");
        }
        if (alignments == null || alignments.isEmpty()) {
            throw new InvalidValueException("alignments", "must list at least one alignment");
        }
        if (new LinkedHashSet<>(alignments).size() != alignments.size()) {
            throw new InvalidValueException("alignments", "lists an alignment twice: " + labels(alignments));
        }
        alignments = List.copyOf(alignments);
    }

    /** The number of joints: polygons, then cones. */
    public int size() {
        return polygons + cones;
    }

    /** The same spec with another seed. */
    public FamilySpec withSeed(long s) {
        return new FamilySpec(s, polygons, minVertices, maxVertices, minBoundaryDeg, maxBoundaryDeg, convexShare,
                minGapDeg, cones, minConeDeg, maxConeDeg, alignments, offCenterShare, minOffCenter, maxOffCenter);
    }

    /** The spec with every key spelled out, as {@link FamilyReader} reads it back. */
    public ObjectNode toJson() {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("seed", seed);
        o.put("polygons", polygons);
        o.putArray("vertices").add(minVertices).add(maxVertices);
        o.putArray("boundaryDeg").add(minBoundaryDeg).add(maxBoundaryDeg);
        o.put("convexShare", convexShare);
        o.put("minGapDeg", minGapDeg);
        o.put("cones", cones);
        o.putArray("coneRadiusDeg").add(minConeDeg).add(maxConeDeg);
        ArrayNode a = o.putArray("alignments");
        alignments.forEach(x -> a.add(x.label()));
        o.put("offCenterShare", offCenterShare);
        o.putArray("offCenter").add(minOffCenter).add(maxOffCenter);
        return o;
    }

    private static void count(String key, int n) {
        if (n < 0 || n > MAX_JOINTS) {
            throw new InvalidValueException(key, "must be an integer in [0, " + MAX_JOINTS + "], got " + n);
        }
    }

    private static void range(String key, double lo, double hi) {
        if (!(lo > 0 && lo <= hi && hi < 180)) {
            throw new InvalidValueException(key, "must be [min, max] degrees with 0 < min <= max < 180, got ["
                    + lo + ", " + hi + "]");
        }
    }

    private static void share(String key, double s) {
        if (!(s >= 0 && s <= 1)) {
            throw new InvalidValueException(key, "must be in [0, 1], got " + s);
        }
    }

    private static String labels(List<Alignment> as) {
        return as.stream().map(Alignment::label).toList().toString();
    }
}
