package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.evojoint.constraint.Shapes.g;
import static org.evojoint.constraint.Shapes.gnomonic;

import java.util.List;

import org.assertj.core.api.ThrowableAssert.ThrowingCallable;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** Degenerate constraints are refused with a message that names the problem; legitimate odd ones are not. */
class ConstraintValidationTest {

    private static void refused(ThrowingCallable build, String... messageParts) {
        assertThatThrownBy(build).isInstanceOf(InvalidConstraintException.class)
                .hasMessageContainingAll(messageParts);
    }

    @Test
    void degenerateCones() {
        refused(() -> ConeConstraint.ofDegrees(Vec3.Y, 0), "radius", "strictly between 0 and 180", "got 0.0");
        refused(() -> ConeConstraint.ofDegrees(Vec3.Y, 180), "radius", "got 180.0");
        refused(() -> ConeConstraint.ofDegrees(Vec3.Y, -5), "radius", "got -5.0");
        refused(() -> ConeConstraint.ofDegrees(Vec3.Y, Double.NaN), "radius", "got NaN");
        refused(() -> ConeConstraint.ofDegrees(Vec3.Y, Double.POSITIVE_INFINITY), "radius");
        refused(() -> ConeConstraint.ofDegrees(Vec3.ZERO, 20), "centre", "not a direction");
        refused(() -> ConeConstraint.ofDegrees(Vec3.of(Double.NaN, 1, 0), 20), "centre", "not a direction");
    }

    @Test
    void acceptsConesJustInsideTheLimits() {
        assertThat(ConeConstraint.ofDegrees(Vec3.Y, 1e-6).contains(Vec3.Y)).isTrue();
        assertThat(ConeConstraint.ofDegrees(Vec3.Y, 179.999).contains(Vec3.X)).isTrue();
    }

    @Test
    void tooFewVertices() {
        refused(() -> PolygonConstraint.of(Vec3.Y, List.of(g(1, 0), g(0, 1))), "at least 3 vertices", "got 2");
        refused(() -> PolygonConstraint.of(Vec3.Y, List.of()), "at least 3 vertices", "got 0");
    }

    @Test
    void badCentre() {
        refused(() -> PolygonConstraint.of(Vec3.ZERO, Shapes.square()), "centre", "not a direction");
    }

    @Test
    void vertexThatIsNotADirection() {
        refused(() -> PolygonConstraint.of(Vec3.Y, List.of(g(-1, -1), Vec3.ZERO, g(1, 1), g(-1, 1))),
                "vertex 1", "not a direction");
        refused(() -> PolygonConstraint.of(Vec3.Y, List.of(g(-1, -1), g(1, -1), Vec3.of(0, Double.NaN, 1))),
                "vertex 2", "not a direction");
    }

    @Test
    void repeatedNeighbouringVertex() {
        refused(() -> PolygonConstraint.of(Vec3.Y, gnomonic(-1, -1, 1, -1, 1, -1, 1, 1, -1, 1)),
                "vertices 1 and 2", "same point");
        // the last vertex repeating the first is the same mistake across the wrap-around
        refused(() -> PolygonConstraint.of(Vec3.Y, gnomonic(-1, -1, 1, -1, 1, 1, -1, 1, -1, -1)),
                "vertices 4 and 0", "same point");
    }

    @Test
    void antipodalNeighbours() {
        refused(() -> PolygonConstraint.of(Vec3.Y, List.of(Vec3.Z, Vec3.X, Vec3.Z.negate())),
                "vertices 2 and 0", "antipodal");
        refused(() -> PolygonConstraint.of(Vec3.Z, List.of(Vec3.Y, Vec3.X, Vec3.X.negate())),
                "vertices 1 and 2", "antipodal");
    }

    @Test
    void selfIntersectingBowTie() {
        refused(() -> PolygonConstraint.of(g(0.5, 0), gnomonic(-1, -1, 1, 1, 1, -1, -1, 1)),
                "edges 0-1 and 2-3", "cross", "not simple");
    }

    @Test
    void edgesThatTouch() {
        // vertex 3 lands in the middle of edge 0-1, which is not one of its own edges
        refused(() -> PolygonConstraint.of(g(1, 0), gnomonic(-2, -1, 2, -1, 2, 1, 0, -1, -2, 1)),
                "edges 0-1 and 2-3", "touch", "not simple");
        // a figure eight pinched at a shared vertex
        refused(() -> PolygonConstraint.of(g(-0.5, 0), gnomonic(-1, -1, 0, 0, 1, -1, 1, 1, 0, 0, -1, 1)),
                "touch", "not simple");
    }

    @Test
    void foldBack() {
        // after (1, 1) the boundary runs back along the same great circle to (1, 0)
        refused(() -> PolygonConstraint.of(g(0, -0.5), gnomonic(-1, -1, 1, -1, 1, 1, 1, 0)),
                "edges 1-2 and 2-3", "fold back");
        // a spike out and back along one great circle
        refused(() -> PolygonConstraint.of(Vec3.Y, gnomonic(-1, -1, 1, -1, 1, 0, 2, 0, 1.5, 0, 1, 0.5, -1, 1)),
                "fold back");
    }

    @Test
    void centreOnTheBoundary() {
        refused(() -> PolygonConstraint.of(g(1, 0.3), Shapes.square()), "centre", "lies on the boundary");
        refused(() -> PolygonConstraint.of(g(1, 1), Shapes.square()), "centre", "lies on the boundary");
        refused(() -> PolygonConstraint.of(g(-1, 1).times(5), Shapes.square()), "centre", "lies on the boundary");
    }

    @Test
    void acceptsAStraightVertexInTheMiddleOfAnEdge() {
        PolygonConstraint p = PolygonConstraint.of(Vec3.Y, gnomonic(-1, -1, 0, -1, 1, -1, 1, 1, -1, 1));
        assertThat(p.contains(g(0.5, -0.9))).isTrue();
        assertThat(p.contains(g(0.5, -1.1))).isFalse();
    }

    @Test
    void acceptsAUShapeWhoseTwoTipsLieOnOneGreatCircle() {
        // a U: the tops of both arms lie on the line b = 2, so two non-adjacent edges share a great circle
        // (and the extension of each arm's top passes through a vertex of the other) without meeting
        PolygonConstraint p = PolygonConstraint.of(g(0, -0.5), Shapes.uShape());
        assertThat(p.contains(g(1, 1.5))).isTrue(); // right arm
        assertThat(p.contains(g(-1, 1.5))).isTrue(); // left arm
        assertThat(p.contains(g(0, 1))).isFalse(); // between the arms
        assertThat(p.contains(g(0, 2.5))).isFalse(); // above the gap, on neither arm
        assertThat(p.contains(g(1, 2.5))).isFalse();
    }

    @Test
    void acceptsAnObliqueEShapeWithThreeArmTopsOnOneGreatCircle() {
        List<Vec3> e = Shapes.rotated(Shapes.TILT, gnomonic(-2.5, -1, 2.5, -1, 2.5, 2, 1.5, 2, 1.5, 0, 0.5, 0,
                0.5, 2, -0.5, 2, -0.5, 0, -1.5, 0, -1.5, 2, -2.5, 2));
        PolygonConstraint p = PolygonConstraint.of(Shapes.TILT.rotate(g(0, -0.5)), e);
        for (double a : new double[] {-2, 0, 2}) {
            assertThat(p.contains(Shapes.TILT.rotate(g(a, 1.5)))).as("arm at %s", a).isTrue();
        }
        for (double a : new double[] {-1, 1}) {
            assertThat(p.contains(Shapes.TILT.rotate(g(a, 1.5)))).as("gap at %s", a).isFalse();
        }
    }
}
