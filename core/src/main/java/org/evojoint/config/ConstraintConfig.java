package org.evojoint.config;

import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Vec3;

/** The {@code constraint} section: which region of endpoint directions is valid. */
public sealed interface ConstraintConfig {

    String type();

    Vec3 center();

    /** The constraint itself; a degenerate one raises {@link org.evojoint.constraint.InvalidConstraintException}. */
    Constraint build();

    /** {@code {"type": "cone", "center": ..., "radiusDeg": r}}. */
    record Cone(Vec3 center, double radiusDeg) implements ConstraintConfig {
        @Override
        public String type() {
            return "cone";
        }

        @Override
        public Constraint build() {
            return ConeConstraint.ofDegrees(center, radiusDeg);
        }
    }

    /** {@code {"type": "polygon", "center": [x, y, z], "vertices": [[x, y, z], ...]}}. */
    record Polygon(Vec3 center, List<Vec3> vertices) implements ConstraintConfig {
        public Polygon {
            vertices = List.copyOf(vertices);
        }

        @Override
        public String type() {
            return "polygon";
        }

        @Override
        public Constraint build() {
            return PolygonConstraint.of(center, vertices);
        }
    }
}
