package org.evojoint.family;

import java.util.List;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * A generated family: its spec and its joints in order (the polygons, then the cones). Immutable.
 *
 * @param spec   what it was drawn from, seed included
 * @param joints the joints, with distinct names
 */
public record Family(FamilySpec spec, List<FamilyJoint> joints) {

    public static final String FORMAT = "evojoint-family";
    public static final int VERSION = 1;

    public Family {
        joints = List.copyOf(joints);
    }

    /** {@code {"format", "version", "spec", "joints": [...]}}: what {@code evojoint family} writes. */
    public ObjectNode toJson() {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("format", FORMAT);
        o.put("version", VERSION);
        o.set("spec", spec.toJson());
        ArrayNode a = o.putArray("joints");
        joints.forEach(j -> a.add(j.toJson()));
        return o;
    }
}
