package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;

import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.evojoint.quaternion.GeometryArbitraries.UnitVectors;

/**
 * {@code between(a, b)}: the minimal rotation taking a onto b. Tolerances that involve the axis grow like
 * {@code 1 / sin(angle)}, the conditioning of {@code a x b / |a x b|}.
 */
class BetweenProperties {

    private static double axisTolerance(Vec3 a, Vec3 b) {
        return 1e-13 + 1e-15 / a.cross(b).norm();
    }

    @Property(tries = 1000)
    void rotatesAOntoB(@ForAll(supplier = UnitVectors.class) Vec3 a, @ForAll(supplier = UnitVectors.class) Vec3 b) {
        Assume.that(a.cross(b).norm() > 1e-6 || a.dot(b) > 0);
        Quaternion q = Quaternion.between(a, b);
        assertThat(q.isUnit(1e-14)).isTrue();
        assertClose(q.rotate(a), b, axisTolerance(a, b));
    }

    @Property(tries = 1000)
    void hasNonNegativeWAndTheAngleBetweenTheDirections(@ForAll(supplier = UnitVectors.class) Vec3 a,
                                                         @ForAll(supplier = UnitVectors.class) Vec3 b) {
        Quaternion q = Quaternion.between(a, b);
        assertThat(q.w()).isGreaterThanOrEqualTo(0);
        assertThat(q.rotationAngle()).isCloseTo(a.angleTo(b), within(1e-14));
    }

    @Property(tries = 1000)
    void axisIsPerpendicularToBothAlongAxB(@ForAll(supplier = UnitVectors.class) Vec3 a,
                                           @ForAll(supplier = UnitVectors.class) Vec3 b) {
        Assume.that(a.cross(b).norm() > 1e-9);
        Vec3 axis = Quaternion.between(a, b).axis();
        double tol = axisTolerance(a, b);
        assertThat(axis.dot(a)).isCloseTo(0, within(tol));
        assertThat(axis.dot(b)).isCloseTo(0, within(tol));
        assertThat(axis.dot(a.cross(b))).isPositive();
    }

    @Property(tries = 300)
    void doesNotNeedUnitInputs(@ForAll(supplier = UnitVectors.class) Vec3 a, @ForAll(supplier = UnitVectors.class) Vec3 b,
                               @ForAll @Scale(12) @DoubleRange(min = 1e-3, max = 1e3) double sa,
                               @ForAll @Scale(12) @DoubleRange(min = 1e-3, max = 1e3) double sb) {
        Assume.that(a.cross(b).norm() > 1e-6);
        assertClose(Quaternion.between(a.times(sa), b.times(sb)), Quaternion.between(a, b), axisTolerance(a, b));
    }

    @Property(tries = 300)
    void exactlyOppositeDirectionsGiveAValidHalfTurn(@ForAll(supplier = UnitVectors.class) Vec3 a) {
        Quaternion q = Quaternion.between(a, a.negate());
        assertThat(q.w()).isZero();
        assertThat(q.isUnit(1e-14)).isTrue();
        assertThat(q.rotationAngle()).isCloseTo(Math.PI, within(1e-15));
        assertThat(q.axis().dot(a)).isCloseTo(0, within(1e-15));
        assertClose(q.rotate(a), a.negate(), 1e-14);
    }

    @Property(tries = 100)
    void parallelDirectionsGiveTheIdentity(@ForAll(supplier = UnitVectors.class) Vec3 a) {
        assertClose(Quaternion.between(a, a), Quaternion.IDENTITY, 0);
    }

    @Example
    void xToYIsAQuarterTurnAboutZ() {
        assertClose(Quaternion.between(Vec3.X, Vec3.Y), Quaternion.fromAxisAngle(Vec3.Z, Math.PI / 2), 1e-15);
        Quaternion half = Quaternion.between(Vec3.Y, Vec3.Y.negate());
        assertClose(half.rotate(Vec3.Y), Vec3.Y.negate(), 1e-15);
    }
}
