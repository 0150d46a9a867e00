package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;

import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

class ConeContainsTest {

    private static final double DEG = Math.PI / 180;

    @Test
    void twentyDegreeConeAboutY() {
        ConeConstraint cone = ConeConstraint.ofDegrees(Vec3.Y, 20);
        assertThat(cone.radius()).isEqualTo(20 * DEG, org.assertj.core.api.Assertions.within(1e-15));
        SplittableRandom rnd = new SplittableRandom(11);
        for (int i = 0; i < 50; i++) {
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 0, rnd))).isTrue();
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 10 * DEG, rnd))).isTrue();
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 19.99 * DEG, rnd))).isTrue();
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 20.01 * DEG, rnd))).isFalse();
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 90 * DEG, rnd))).isFalse();
            assertThat(cone.contains(Sampling.atAngle(Vec3.Y, 179.9 * DEG, rnd))).isFalse();
        }
        assertThat(cone.contains(Vec3.Y.negate())).isFalse();
        assertThat(cone.contains(Vec3.X)).isFalse();
    }

    @Test
    void itsTextGivesTheRadiusInDegreesWithoutRoundingNoise() {
        assertThat(ConeConstraint.ofDegrees(Vec3.Y, 60).radiusDegrees()).isNotEqualTo(60.0); // the noise itself
        assertThat(ConeConstraint.ofDegrees(Vec3.Y, 60).toString()).endsWith(", radius 60.0 deg)");
        assertThat(ConeConstraint.ofDegrees(Vec3.Y, 22.5).toString()).endsWith(", radius 22.5 deg)");
    }

    @Test
    void theBoundaryCountsAsInsideWithinItsTolerance() {
        ConeConstraint cone = ConeConstraint.ofDegrees(Vec3.Y, 20);
        SplittableRandom rnd = new SplittableRandom(12);
        for (int i = 0; i < 50; i++) {
            double az = rnd.nextDouble(2 * Math.PI);
            assertThat(cone.contains(Sampling.direction(Vec3.Y, cone.radius(), az))).isTrue();
            assertThat(cone.contains(Sampling.direction(Vec3.Y, cone.radius() + 1e-10, az))).isTrue();
            assertThat(cone.contains(Sampling.direction(Vec3.Y, cone.radius() + 1e-8, az))).isFalse();
        }
    }

    @Test
    void coneWiderThanAHemisphereAboutAnObliqueCentre() {
        Vec3 c = Shapes.OBLIQUE;
        ConeConstraint cone = ConeConstraint.ofDegrees(c.times(3), 135); // the centre is normalised
        assertThat(cone.center().isUnit(1e-15)).isTrue();
        SplittableRandom rnd = new SplittableRandom(13);
        for (int i = 0; i < 50; i++) {
            assertThat(cone.contains(Sampling.atAngle(c, 90 * DEG, rnd))).isTrue();
            assertThat(cone.contains(Sampling.atAngle(c, 134.9 * DEG, rnd))).isTrue();
            assertThat(cone.contains(Sampling.atAngle(c, 135.1 * DEG, rnd))).isFalse();
        }
        assertThat(cone.contains(c.negate())).isFalse();
        assertThat(cone.contains(c)).isTrue();
    }
}
