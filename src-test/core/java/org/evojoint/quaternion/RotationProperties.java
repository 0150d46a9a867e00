package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;

import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.GeometryArbitraries.UnitVectors;

/** Unit quaternions as rotations: {@code rotate}, axis-angle, {@code canonical}. */
class RotationProperties {

    private static final double EPS = 1e-12;

    @Example
    void positiveAngleAboutZTakesXTowardsY() {
        Quaternion q = Quaternion.fromAxisAngle(Vec3.Z, Math.PI / 2);
        assertClose(q.rotate(Vec3.X), Vec3.Y, 1e-15);
        assertClose(Quaternion.fromAxisAngle(Vec3.X, Math.PI / 2).rotate(Vec3.Y), Vec3.Z, 1e-15);
    }

    @Property(tries = 500)
    void rotateEqualsTheFullSandwichProduct(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                                            @ForAll(supplier = UnitVectors.class) Vec3 dir,
                                            @ForAll @Scale(12) @DoubleRange(min = 0.01, max = 10) double length) {
        Vec3 v = dir.times(length);
        Quaternion full = q.multiply(Quaternion.of(0, v.x(), v.y(), v.z())).multiply(q.conjugate());
        assertThat(full.w()).isCloseTo(0, within(EPS * length));
        assertClose(q.rotate(v), full.vector(), EPS * length);
    }

    @Property(tries = 500)
    void rotatePreservesLength(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                               @ForAll(supplier = UnitVectors.class) Vec3 dir,
                               @ForAll @Scale(12) @DoubleRange(min = 0.01, max = 10) double length) {
        assertThat(q.rotate(dir.times(length)).norm()).isCloseTo(length, within(EPS * length));
    }

    @Property(tries = 300)
    void oppositeQuaternionsRotateIdentically(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                                              @ForAll(supplier = UnitVectors.class) Vec3 v) {
        assertClose(q.negate().rotate(v), q.rotate(v), 1e-15);
    }

    @Property(tries = 500)
    void axisAngleRoundTrip(@ForAll(supplier = UnitVectors.class) Vec3 axis,
                            @ForAll @Scale(12) @DoubleRange(min = 1e-6, max = 3.141592) double angle) {
        Quaternion q = Quaternion.fromAxisAngle(axis, angle);
        assertThat(q.isUnit(1e-15)).isTrue();
        assertThat(q.w()).isCloseTo(Math.cos(angle / 2), within(1e-15));
        assertThat(q.rotationAngle()).isCloseTo(angle, within(EPS));
        assertClose(q.axis(), axis, EPS);
        // the axis is fixed, a perpendicular vector turns by the angle
        assertClose(q.rotate(axis), axis, EPS);
        Vec3 perp = axis.anyPerpendicular();
        assertThat(perp.angleTo(q.rotate(perp))).isCloseTo(angle, within(EPS));
        assertThat(axis.dot(perp.cross(q.rotate(perp)))).isPositive();
    }

    @Property(tries = 300)
    void axisAngleOfANonUnitAxisIsNormalised(@ForAll(supplier = UnitVectors.class) Vec3 axis,
                                             @ForAll @Scale(12) @DoubleRange(min = 1e-3, max = 1e3) double scale,
                                             @ForAll @Scale(12) @DoubleRange(min = 0, max = 6) double angle) {
        assertClose(Quaternion.fromAxisAngle(axis.times(scale), angle), Quaternion.fromAxisAngle(axis, angle), EPS);
    }

    @Property(tries = 300)
    void negatedAxisAngleReportsTheSameAxisAndAngle(@ForAll(supplier = UnitVectors.class) Vec3 axis,
                                                    @ForAll @Scale(12) @DoubleRange(min = 1e-6, max = 3.141592) double angle) {
        Quaternion q = Quaternion.fromAxisAngle(axis, angle).negate();
        assertThat(q.rotationAngle()).isCloseTo(angle, within(EPS));
        assertClose(q.axis(), axis, EPS);
    }

    @Property(tries = 500)
    void canonicalHasNonNegativeWAndIsTheSameRotation(@ForAll(supplier = UnitQuaternions.class) Quaternion q) {
        Quaternion c = q.canonical();
        assertThat(c.w()).isGreaterThanOrEqualTo(0);
        // the same rotation, by sign alone: c is exactly q or -q
        assertThat(c.equals(q, 0) || c.equals(q.negate(), 0)).as("%s is %s or its negation", c, q).isTrue();
        assertThat(q.negate().canonical().equals(c, 0)).as("canonical of -q is canonical of q").isTrue();
    }

    @Example
    void canonicalOfAHalfTurnPicksAPositiveFirstComponent() {
        assertClose(Quaternion.of(0, -0.6, 0.8, 0).canonical(), Quaternion.of(0, 0.6, -0.8, 0), 0);
        assertClose(Quaternion.of(0, 0, -1, 0).canonical(), Quaternion.of(0, 0, 1, 0), 0);
        assertClose(Quaternion.of(0, 0, 0, 1).canonical(), Quaternion.of(0, 0, 0, 1), 0);
    }

    @Example
    void identityHasAngleZeroAndAxisX() {
        assertThat(Quaternion.IDENTITY.rotationAngle()).isZero();
        assertThat(Quaternion.IDENTITY.axis()).isEqualTo(Vec3.X);
    }
}
