package org.evojoint.config;

import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.InvalidConstraintException;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.io.Checks;
import org.evojoint.io.Labeled;
import org.evojoint.quaternion.Vec3;

/**
 * The {@code constraint} section: which region of endpoint directions is valid. Immutable; the values validate
 * themselves, a degenerate constraint included (reported at {@code constraint.radiusDeg} or
 * {@code constraint.vertices}), and {@code toBuilder()} changes single keys.
 */
public sealed interface ConstraintConfig {

    /** The shapes, as {@code constraint.type} names them. */
    enum Shape implements Labeled {
        CONE("cone"), POLYGON("polygon");

        private final String label;

        Shape(String label) {
            this.label = label;
        }

        @Override
        public String label() {
            return label;
        }

        /** Every label, in declaration order. */
        public static List<String> labels() {
            return Labeled.labels(values());
        }
    }

    Shape shape();

    Vec3 center();

    /** The constraint itself (valid: the values were checked when this was made). */
    Constraint build();

    /**
     * The same constraint with its centre and vertices as unit vectors: two configurations of one joint that give
     * their directions at different lengths compare equal after it (normalising is idempotent).
     */
    default ConstraintConfig withUnitDirections() {
        if (this instanceof Cone cone) {
            return new Cone(cone.center().normalize(), cone.radiusDeg());
        }
        Polygon p = (Polygon) this;
        return new Polygon(p.center().normalize(), p.vertices().stream().map(Vec3::normalize).toList());
    }

    /** {@code {"type": "cone", "center": ..., "radiusDeg": r}}; the radius in (0, 180) degrees. */
    record Cone(Vec3 center, double radiusDeg) implements ConstraintConfig {
        public Cone {
            direction("constraint.center", center);
            Checks.numberIn("constraint.radiusDeg", radiusDeg, 0, 180, false, false);
            checkBuilds(() -> ConeConstraint.ofDegrees(center, radiusDeg), "constraint.radiusDeg");
        }

        @Override
        public Shape shape() {
            return Shape.CONE;
        }

        @Override
        public Constraint build() {
            return ConeConstraint.ofDegrees(center, radiusDeg);
        }

        public Builder toBuilder() {
            return new Builder(this);
        }

        /** Changes the keys of a {@link Cone} one at a time; {@link #build()} validates the result. */
        public static final class Builder {
            private Vec3 center;
            private double radiusDeg;

            private Builder(Cone c) {
                center = c.center;
                radiusDeg = c.radiusDeg;
            }

            public Builder center(Vec3 v) {
                center = v;
                return this;
            }

            public Builder radiusDeg(double v) {
                radiusDeg = v;
                return this;
            }

            public Cone build() {
                return new Cone(center, radiusDeg);
            }
        }
    }

    /**
     * {@code {"type": "polygon", "center": [x, y, z], "vertices": [[x, y, z], ...]}}: at least 3 vertices, a simple
     * polygon whose boundary the centre is not on.
     */
    record Polygon(Vec3 center, List<Vec3> vertices) implements ConstraintConfig {
        public Polygon {
            direction("constraint.center", center);
            vertices = List.copyOf(Checks.allPresent("constraint.vertices", vertices));
            List<Vec3> vs = vertices;
            checkBuilds(() -> PolygonConstraint.of(center, vs), "constraint.vertices");
        }

        @Override
        public Shape shape() {
            return Shape.POLYGON;
        }

        @Override
        public Constraint build() {
            return PolygonConstraint.of(center, vertices);
        }

        public Builder toBuilder() {
            return new Builder(this);
        }

        /** Changes the keys of a {@link Polygon} one at a time; {@link #build()} validates the result. */
        public static final class Builder {
            private Vec3 center;
            private List<Vec3> vertices;

            private Builder(Polygon p) {
                center = p.center;
                vertices = p.vertices;
            }

            public Builder center(Vec3 v) {
                center = v;
                return this;
            }

            public Builder vertices(List<Vec3> v) {
                vertices = v;
                return this;
            }

            public Polygon build() {
                return new Polygon(center, vertices);
            }
        }
    }

    private static void direction(String key, Vec3 v) {
        Checks.present(key, v);
        boolean finite = Double.isFinite(v.x()) && Double.isFinite(v.y()) && Double.isFinite(v.z());
        Checks.require(finite && (v.x() != 0 || v.y() != 0 || v.z() != 0), key, "must be a non-zero vector, got " + v);
    }

    /** A degenerate constraint is reported at {@code key}, the value that makes it degenerate. */
    private static void checkBuilds(java.util.function.Supplier<Constraint> build, String key) {
        try {
            build.get();
        } catch (InvalidConstraintException e) {
            throw new ConfigException(key, e.getMessage());
        }
    }
}
