package org.evojoint.family;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigWriter;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.io.Labeled;
import org.evojoint.quaternion.Vec3;

/**
 * One joint of a family: its name, the limb's rest direction and the constraint, with what the generator measured
 * of it. Immutable. The measurements are exact geometry of the constraint as built ({@link Joint}'s nearest
 * boundary points), not the values the generator aimed for.
 *
 * @param name            stable and readable: {@code p01-concave-9v-Y}, {@code c03-cone-80-oblique-off}
 * @param shape           convex or concave polygon, or cone
 * @param alignment       the limb alignment it was dealt
 * @param limbAxis        the limb's rest direction (unit)
 * @param constraint      the constraint, as a configuration's {@code constraint} section holds it
 * @param centerOffsetDeg the angle between the constraint's centre and the limb's rest direction (0: centred)
 * @param nearestDeg      the distance from the centre to the nearest boundary point, degrees
 * @param farthestDeg     the distance from the centre to the farthest boundary point, degrees
 * @param reflexVertices  a polygon's vertices with an interior angle above 180 degrees (0 for a cone)
 * @param restMarginDeg   the distance from the rest direction to the boundary: the rest pose is valid, by this much
 */
public record FamilyJoint(String name, Shape shape, FamilySpec.Alignment alignment, Vec3 limbAxis,
                          ConstraintConfig constraint, double centerOffsetDeg, double nearestDeg, double farthestDeg,
                          int reflexVertices, double restMarginDeg) {

    /** What kind of constraint a joint has. */
    public enum Shape implements Labeled {
        CONVEX("convex"), CONCAVE("concave"), CONE("cone");

        private final String label;

        Shape(String label) {
            this.label = label;
        }

        @Override
        public String label() {
            return label;
        }
    }

    public FamilyJoint {
        if (name == null || name.isEmpty() || shape == null || alignment == null || limbAxis == null
                || constraint == null) {
            throw new IllegalArgumentException("a family joint needs its name, shape, alignment, limb and constraint");
        }
    }

    /** The number of a polygon's vertices, 0 for a cone. */
    public int vertexCount() {
        return constraint instanceof ConstraintConfig.Polygon p ? p.vertices().size() : 0;
    }

    /** The limb and constraint as one {@link Joint}. */
    public Joint joint() {
        return new Joint(Limb.along(limbAxis), constraint.build());
    }

    /** The configuration's {@code limb} section of this joint: {@code {"axis": ...}}. */
    public ObjectNode limbJson() {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.set("axis", ConfigWriter.direction(limbAxis));
        return o;
    }

    /** The configuration's {@code constraint} section of this joint. */
    public ObjectNode constraintJson() {
        return ConfigWriter.constraint(constraint);
    }

    /**
     * The joint and its measurements; {@code limb} and {@code constraint} are a configuration's sections. The
     * measurements are rounded to 1e-4 degree, so that they read the same whatever the last bits of a platform's
     * trigonometry.
     */
    public ObjectNode toJson() {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("name", name);
        o.put("shape", shape.label());
        if (vertexCount() > 0) {
            o.put("vertexCount", vertexCount());
            o.put("reflexVertices", reflexVertices);
        }
        o.put("alignment", alignment.label());
        o.put("centerOffsetDeg", round(centerOffsetDeg));
        o.putArray("boundaryDeg").add(round(nearestDeg)).add(round(farthestDeg));
        o.put("restMarginDeg", round(restMarginDeg));
        o.set("limb", limbJson());
        o.set("constraint", constraintJson());
        return o;
    }

    private static double round(double deg) {
        return Math.round(deg * 1e4) / 1e4;
    }
}
