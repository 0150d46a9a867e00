package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The steepness probe against closed forms: a cone's corrected endpoint keeps the direction's azimuth, so it moves
 * by {@code sin(radius) / sin(theta)} times a sideways step at angle {@code theta} from the centre, and jumps only at
 * the opposite point; a U-shaped polygon's notch holds points equally near both arms, across which the corrected
 * endpoint jumps from one arm to the other.
 */
class SteepnessTest {

    static final double DELTA = Math.toRadians(Steepness.DEFAULT_DELTA_DEG);

    /** The direction at {@code thetaDeg} from +Y, towards +X turned by {@code azimuthDeg} about Y. */
    static Vec3 fromY(double thetaDeg, double azimuthDeg) {
        Vec3 d = Quaternion.fromAxisAngle(Vec3.Z, -Math.toRadians(thetaDeg)).rotate(Vec3.Y);
        return Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(azimuthDeg)).rotate(d);
    }

    @Test
    void aConeIsSteepOnlyWhereSinRadiusOverSinThetaExceedsTheFactor() {
        ConeConstraint cone = ConeConstraint.ofDegrees(Vec3.Y, 30);
        // sin 30 / sin theta > 4 from theta = 180 - asin(1/8) = 172.8 degrees on (to first order in delta)
        for (double theta : new double[] {0, 10, 29, 31, 60, 90, 120, 150, 165, 170}) {
            for (double az : new double[] {0, 77, 200}) {
                assertThat(Steepness.steep(cone, fromY(theta, az), DELTA)).as("%s deg", theta).isFalse();
            }
        }
        for (double theta : new double[] {176, 178, 180}) {
            for (double az : new double[] {0, 77, 200}) {
                assertThat(Steepness.steep(cone, fromY(theta, az), DELTA)).as("%s deg", theta).isTrue();
            }
        }
    }

    /** A U opening towards +Z in the plane y = 1 (gnomonic: its straight edges are great-circle arcs). */
    static PolygonConstraint u() {
        double[][] xz = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {0.2, 0.5}, {0.2, -0.2}, {-0.2, -0.2}, {-0.2, 0.5},
            {-0.5, 0.5}};
        List<Vec3> v = java.util.Arrays.stream(xz).map(p -> new Vec3(p[0], 1, p[1])).toList();
        return PolygonConstraint.of(new Vec3(0, 1, -0.35), v);
    }

    @Test
    void aPolygonIsSteepBetweenTheArmsOfItsNotchAndNowhereNearItsEdges() {
        PolygonConstraint u = u();
        Vec3 notch = new Vec3(0, 1, 0.3).normalize();
        assertThat(u.contains(notch)).isFalse();
        // the corrected endpoints of the notch's two sides lie on different arms, about 20 degrees apart
        Vec3 left = new Vec3(-0.03, 1, 0.3).normalize(), right = new Vec3(0.03, 1, 0.3).normalize();
        assertThat(Math.toDegrees(u.nearestBoundary(left).point().angleTo(u.nearestBoundary(right).point())))
                .isGreaterThan(15);

        assertThat(Steepness.steep(u, notch, DELTA)).isTrue();
        assertThat(Steepness.steep(u, new Vec3(0.015, 1, 0.3).normalize(), DELTA)).isTrue(); // within delta
        for (Vec3 calm : new Vec3[] {new Vec3(0.7, 1, 0), new Vec3(0, 1, -0.7), new Vec3(0.35, 1, 0),
            new Vec3(0, 1, -0.35), new Vec3(0.15, 1, 0.3), new Vec3(-0.5, 1, 0.1), new Vec3(0.52, 1, 0.2)}) {
            assertThat(Steepness.steep(u, calm.normalize(), DELTA)).as("%s", calm).isFalse();
        }
    }

    @Test
    void aProbeOutsideItsRangeIsRefused() {
        ConeConstraint cone = ConeConstraint.ofDegrees(Vec3.Y, 30);
        assertThatThrownBy(() -> Steepness.steep(cone, Vec3.Y, 0)).hasMessageContaining("(0, 45) degrees");
        assertThatThrownBy(() -> Steepness.steep(cone, Vec3.Y, Math.toRadians(50)))
                .hasMessageContaining("got 50");
    }
}
