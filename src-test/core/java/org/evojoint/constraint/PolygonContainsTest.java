package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.evojoint.constraint.Shapes.g;

import java.util.List;
import java.util.SplittableRandom;

import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** Hand-picked inside/outside cases, and a comparison with an independent radial inside test. */
class PolygonContainsTest {

    private static final double DEG = Math.PI / 180;

    @Test
    void lShape() {
        PolygonConstraint l = PolygonConstraint.of(Vec3.Y, Shapes.lShape());
        assertThat(l.contains(Vec3.Y)).isTrue();
        assertThat(l.contains(g(0.2, -0.2))).isTrue(); // corner square
        assertThat(l.contains(g(0.6, 0.0))).isTrue(); // arm along +a
        assertThat(l.contains(g(0.7, 0.2))).isTrue();
        assertThat(l.contains(g(0.0, 0.6))).isTrue(); // arm along +b
        assertThat(l.contains(g(-0.2, 0.7))).isTrue();
        assertThat(l.contains(g(0.24, 0.24))).isTrue(); // just inside the notch's corner
        assertThat(l.contains(g(0.26, 0.26))).isFalse(); // just inside the notch
        assertThat(l.contains(g(0.5, 0.5))).isFalse();
        assertThat(l.contains(g(0.7, 0.7))).isFalse();
        assertThat(l.contains(g(0.8, 0.0))).isFalse(); // beyond the arm's end
        assertThat(l.contains(g(-0.3, 0.0))).isFalse();
        assertThat(l.contains(Vec3.Y.negate())).isFalse();
        assertThat(l.contains(Vec3.X)).isFalse();
    }

    @Test
    void fivePointStar() {
        PolygonConstraint star = PolygonConstraint.of(Vec3.Y, Shapes.fivePointStar());
        for (int k = 0; k < 5; k++) {
            double tip = 90 + 72 * k, notch = tip + 36;
            assertThat(star.contains(Shapes.starPoint(0.5, tip))).as("arm %d", k).isTrue();
            assertThat(star.contains(Shapes.starPoint(0.59, tip))).as("arm %d tip", k).isTrue();
            assertThat(star.contains(Shapes.starPoint(0.61, tip))).as("past tip %d", k).isFalse();
            assertThat(star.contains(Shapes.starPoint(0.2, notch))).as("core below notch %d", k).isTrue();
            assertThat(star.contains(Shapes.starPoint(0.3, notch))).as("notch %d", k).isFalse();
            assertThat(star.contains(Shapes.starPoint(0.5, notch))).as("deep notch %d", k).isFalse();
        }
        // the path from the centre to a point beyond a tip runs exactly through that tip vertex
        assertThat(star.contains(Shapes.starPoint(1.0, 90))).isFalse();
        assertThat(star.contains(Shapes.starPoint(0.3, 90 + 36))).isFalse();
    }

    @Test
    void squareCornersSeenAlongTheDiagonal() {
        PolygonConstraint sq = PolygonConstraint.of(Vec3.Y, Shapes.square());
        assertThat(sq.contains(g(0.99, 0.99))).isTrue();
        assertThat(sq.contains(g(1.01, 1.01))).isFalse(); // the direct path grazes the corner vertex
        assertThat(sq.contains(g(2, 2))).isFalse();
        assertThat(sq.contains(g(1.0, 1.0))).isTrue(); // the vertex itself is on the boundary
        assertThat(sq.contains(g(1.0, 0.3))).isTrue(); // on an edge
        assertThat(sq.contains(g(3, 1))).isFalse(); // on the great circle of an edge, beyond its end
    }

    @Test
    void polygonHoldingMoreThanAHemisphere() {
        Vec3 c = Shapes.OBLIQUE;
        PolygonConstraint big = PolygonConstraint.of(c, Shapes.beyondHemisphere(c));
        SplittableRandom rnd = new SplittableRandom(21);
        for (int i = 0; i < 100; i++) {
            assertThat(big.contains(Sampling.atAngle(c, 60 * DEG, rnd))).isTrue();
            assertThat(big.contains(Sampling.atAngle(c, 90 * DEG, rnd))).isTrue();
            assertThat(big.contains(Sampling.atAngle(c, 99.5 * DEG, rnd))).isTrue();
            assertThat(big.contains(Sampling.atAngle(c, 102 * DEG, rnd))).isFalse();
            assertThat(big.contains(Sampling.atAngle(c, 150 * DEG, rnd))).isFalse();
        }
        assertThat(big.contains(c.negate())).isFalse();
    }

    @Test
    void centreOutsideASmallLoopMakesTheBigSideValid() {
        Vec3 c = Shapes.OBLIQUE, far = c.negate();
        PolygonConstraint complement = PolygonConstraint.of(c, Shapes.smallLoop(far));
        SplittableRandom rnd = new SplittableRandom(22);
        assertThat(complement.contains(c)).isTrue();
        assertThat(complement.contains(far)).isFalse();
        for (int i = 0; i < 100; i++) {
            assertThat(complement.contains(Sampling.atAngle(far, 15 * DEG, rnd))).isFalse(); // inside the loop
            assertThat(complement.contains(Sampling.atAngle(far, 30 * DEG, rnd))).isTrue(); // near the antipode
            assertThat(complement.contains(Sampling.atAngle(far, 90 * DEG, rnd))).isTrue();
            assertThat(complement.contains(Sampling.atAngle(c, 30 * DEG, rnd))).isTrue();
        }
    }

    @Test
    void vertexOrderAndRotationDoNotChangeTheRegion() {
        List<Vec3> star = Shapes.irregularStar(Vec3.Y);
        PolygonConstraint forward = PolygonConstraint.of(Vec3.Y, star);
        PolygonConstraint backward = PolygonConstraint.of(Vec3.Y, Shapes.reversed(star));
        PolygonConstraint moved = PolygonConstraint.of(Shapes.TILT.rotate(Vec3.Y), Shapes.rotated(Shapes.TILT, star));
        SplittableRandom rnd = new SplittableRandom(23);
        int inside = 0;
        for (int i = 0; i < 2000; i++) {
            Vec3 u = Sampling.unitVector(rnd);
            boolean in = forward.contains(u);
            inside += in ? 1 : 0;
            assertThat(backward.contains(u)).as("%s", u).isEqualTo(in);
            assertThat(moved.contains(Shapes.TILT.rotate(u))).as("%s", u).isEqualTo(in);
        }
        assertThat(inside).isBetween(200, 1000);
    }

    /** Directions this close to the boundary are left out of the reference comparison. */
    private static final double MARGIN = 1e-7;

    private static void agreesWithRadialReference(PolygonConstraint p, Vec3 pole, boolean centreInLoop, long seed) {
        RadialReference ref = new RadialReference(pole, p.vertices());
        SplittableRandom rnd = new SplittableRandom(seed);
        int compared = 0, valid = 0;
        for (int i = 0; i < 3000; i++) {
            Vec3 u = Sampling.unitVector(rnd);
            double depth = ref.depthInside(u);
            if (Math.abs(depth) < MARGIN) {
                continue;
            }
            boolean expected = (depth > 0) == centreInLoop;
            assertThat(p.contains(u)).as("%s at depth %s", u, depth).isEqualTo(expected);
            compared++;
            valid += expected ? 1 : 0;
        }
        assertThat(compared).isGreaterThan(2900);
        assertThat(valid).isBetween(30, compared - 30); // both answers were exercised
    }

    @Test
    void irregularConcaveStarAgreesWithTheRadialReference() {
        agreesWithRadialReference(PolygonConstraint.of(Vec3.Y, Shapes.irregularStar(Vec3.Y)), Vec3.Y, true, 31);
        Vec3 pole = Shapes.OBLIQUE;
        agreesWithRadialReference(PolygonConstraint.of(pole, Shapes.irregularStar(pole)), pole, true, 32);
    }

    @Test
    void complementOfTheStarAgreesWithTheRadialReference() {
        Vec3 pole = Shapes.OBLIQUE;
        agreesWithRadialReference(PolygonConstraint.of(pole.negate(), Shapes.irregularStar(pole)), pole, false, 33);
    }

    @Test
    void handMadeShapesAgreeWithTheRadialReference() {
        agreesWithRadialReference(PolygonConstraint.of(Vec3.Y, Shapes.lShape()), Vec3.Y, true, 34);
        agreesWithRadialReference(PolygonConstraint.of(Vec3.Y, Shapes.fivePointStar()), Vec3.Y, true, 35);
        Vec3 c = Shapes.OBLIQUE;
        agreesWithRadialReference(PolygonConstraint.of(c, Shapes.beyondHemisphere(c)), c, true, 36);
        agreesWithRadialReference(PolygonConstraint.of(c, Shapes.smallLoop(c.negate())), c.negate(), false, 37);
    }
}
