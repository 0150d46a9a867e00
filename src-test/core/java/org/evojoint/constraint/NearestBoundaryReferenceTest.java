package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.SplittableRandom;

import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** Production nearest-boundary answers against the independent {@link BruteForceBoundary} search. */
class NearestBoundaryReferenceTest {

    private static final int DIRECTIONS = 400;

    private static void agreeOnPolygon(Vec3 centre, List<Vec3> vertices, long seed) {
        PolygonConstraint p = PolygonConstraint.of(centre, vertices);
        SplittableRandom rnd = new SplittableRandom(seed);
        int pointsCompared = 0;
        for (int i = 0; i < DIRECTIONS; i++) {
            Vec3 u = Sampling.unitVector(rnd);
            BoundaryPoint got = p.nearestBoundary(u);
            BruteForceBoundary.Result ref = BruteForceBoundary.polygon(p.vertices(), u);
            assertThat(got.distance()).as("distance from %s", u).isCloseTo(ref.distance(), within(1e-9));
            assertThat(got.point().isUnit(1e-14)).isTrue();
            assertThat(got.point().angleTo(u)).as("reported point is at the reported distance")
                    .isCloseTo(got.distance(), within(1e-12));
            if (ref.clearlyUnique()) {
                assertThat(got.unique()).as("unique for %s", u).isTrue();
                assertThat(got.point().distanceTo(ref.point())).as("point for %s", u).isLessThan(1e-9);
                pointsCompared++;
            }
        }
        assertThat(pointsCompared).isGreaterThan(DIRECTIONS * 9 / 10);
    }

    @Test
    void irregularConcaveStar() {
        agreeOnPolygon(Vec3.Y, Shapes.irregularStar(Vec3.Y), 41);
        agreeOnPolygon(Shapes.OBLIQUE, Shapes.irregularStar(Shapes.OBLIQUE), 42);
    }

    @Test
    void complementOfTheIrregularStar() {
        agreeOnPolygon(Shapes.OBLIQUE.negate(), Shapes.irregularStar(Shapes.OBLIQUE), 43);
    }

    @Test
    void lShapeFivePointStarAndU() {
        agreeOnPolygon(Vec3.Y, Shapes.lShape(), 44);
        agreeOnPolygon(Shapes.TILT.rotate(Vec3.Y), Shapes.rotated(Shapes.TILT, Shapes.fivePointStar()), 45);
        agreeOnPolygon(Shapes.g(0, -0.5), Shapes.uShape(), 50);
    }

    @Test
    void polygonBeyondAHemisphereAndASmallLoop() {
        agreeOnPolygon(Shapes.OBLIQUE, Shapes.beyondHemisphere(Shapes.OBLIQUE), 46);
        agreeOnPolygon(Shapes.OBLIQUE, Shapes.smallLoop(Shapes.OBLIQUE.negate()), 47);
    }

    @Test
    void directionsNearTheBoundary() {
        // points just off the edges (both sides) and near the vertices, where the vertex/edge choice is made
        List<Vec3> vs = Shapes.irregularStar(Vec3.Y);
        PolygonConstraint p = PolygonConstraint.of(Vec3.Y, vs);
        SplittableRandom rnd = new SplittableRandom(48);
        for (int i = 0; i < 300; i++) {
            int e = rnd.nextInt(vs.size());
            Vec3 onEdge = Sampling.slerp(vs.get(e), vs.get((e + 1) % vs.size()), rnd.nextDouble(-0.05, 1.05));
            Vec3 u = Sampling.atAngle(onEdge.normalize(), rnd.nextDouble(1e-6, 0.05), rnd);
            BoundaryPoint got = p.nearestBoundary(u);
            BruteForceBoundary.Result ref = BruteForceBoundary.polygon(vs, u);
            assertThat(got.distance()).as("distance from %s", u).isCloseTo(ref.distance(), within(1e-9));
            if (ref.clearlyUnique()) {
                assertThat(got.point().distanceTo(ref.point())).as("point for %s", u).isLessThan(1e-9);
            }
        }
    }

    @Test
    void cones() {
        SplittableRandom rnd = new SplittableRandom(49);
        double[] radii = {20, 5, 60, 90, 135, 170};
        for (double r : radii) {
            Vec3 c = Sampling.unitVector(rnd);
            ConeConstraint cone = ConeConstraint.ofDegrees(c, r);
            for (int i = 0; i < DIRECTIONS / 2; i++) {
                Vec3 u = Sampling.unitVector(rnd);
                BoundaryPoint got = cone.nearestBoundary(u);
                BruteForceBoundary.Result ref = BruteForceBoundary.cone(c, Math.toRadians(r), u);
                assertThat(got.distance()).as("r=%s, u=%s", r, u).isCloseTo(ref.distance(), within(1e-9));
                assertThat(ref.clearlyUnique()).isTrue();
                assertThat(got.unique()).isTrue();
                assertThat(got.point().distanceTo(ref.point())).as("r=%s, u=%s", r, u).isLessThan(1e-9);
                assertThat(got.point().angleTo(c)).isCloseTo(Math.toRadians(r), within(1e-12));
            }
        }
    }
}
