package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.constraint.Shapes.g;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** Directions with no unique nearest boundary point are reported as such; generic ones are not. */
class BoundaryUniquenessTest {

    @Test
    void coneCentreAndItsAntipode() {
        Vec3 c = Shapes.OBLIQUE;
        ConeConstraint cone = ConeConstraint.ofDegrees(c, 20);
        BoundaryPoint atCentre = cone.nearestBoundary(c);
        assertThat(atCentre.unique()).isFalse();
        assertThat(atCentre.distance()).isCloseTo(Math.toRadians(20), within(1e-15));
        assertThat(atCentre.point().angleTo(c)).isCloseTo(Math.toRadians(20), within(1e-14));

        BoundaryPoint atAntipode = cone.nearestBoundary(c.negate());
        assertThat(atAntipode.unique()).isFalse();
        assertThat(atAntipode.distance()).isCloseTo(Math.toRadians(160), within(1e-15));
        assertThat(BruteForceBoundary.cone(c, Math.toRadians(20), c.negate()).clearlyTied()).isTrue();

        // a correction from the antipode exists but is flagged as not unique
        Joint joint = new Joint(Limb.along(c), cone);
        Correction k = joint.correct(Quaternion.between(c, c.negate()));
        assertThat(k.valid()).isFalse();
        assertThat(k.unique()).isFalse();
        assertThat(joint.isValid(k.corrected())).isTrue();

        assertThat(cone.nearestBoundary(Shapes.TILT.rotate(c)).unique()).isTrue();
    }

    @Test
    void insidePointOnTheDiagonalOfASquareIsEquidistantFromTwoEdges() {
        PolygonConstraint sq = PolygonConstraint.of(Vec3.Y, Shapes.square());
        Vec3 u = g(0.6, 0.6);
        BruteForceBoundary.Result ref = BruteForceBoundary.polygon(sq.vertices(), u);
        assertThat(ref.clearlyTied()).isTrue();
        BoundaryPoint got = sq.nearestBoundary(u);
        assertThat(got.unique()).isFalse();
        assertThat(got.distance()).isCloseTo(ref.distance(), within(1e-12));
        // off the diagonal the nearer edge wins
        assertThat(sq.nearestBoundary(g(0.6, 0.59)).unique()).isTrue();
        assertThat(sq.nearestBoundary(g(0.0, 0.0)).unique()).isFalse(); // the centre: four edges tie
    }

    @Test
    void outsidePointOnTheBisectorOfANotchIsEquidistantFromItsTwoEdges() {
        PolygonConstraint star = PolygonConstraint.of(Vec3.Y, Shapes.fivePointStar());
        // the star's mirror line through the notch at plane angle 90 + 36 degrees
        Vec3 u = Shapes.starPoint(0.32, 126);
        assertThat(star.contains(u)).isFalse();
        BruteForceBoundary.Result ref = BruteForceBoundary.polygon(star.vertices(), u);
        assertThat(ref.clearlyTied()).isTrue();
        assertThat(star.nearestBoundary(u).unique()).isFalse();
        Correction k = new Joint(Limb.along(Vec3.Y), star).correct(Quaternion.between(Vec3.Y, u));
        assertThat(k.valid()).isFalse();
        assertThat(k.unique()).isFalse();
        // a vertex is one point even though two edges end there
        assertThat(star.nearestBoundary(Shapes.starPoint(0.7, 90)).unique()).isTrue();
    }
}
