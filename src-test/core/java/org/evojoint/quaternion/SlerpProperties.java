package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;

/** Spherical linear interpolation between rotations. */
class SlerpProperties {

    private static final double EPS = 1e-12;

    @Property(tries = 500)
    void hitsBothEndpointsOnTheShortSide(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                         @ForAll(supplier = UnitQuaternions.class) Quaternion b) {
        assertClose(Quaternion.slerp(a, b, 0), a, EPS);
        Quaternion end = Quaternion.slerp(a, b, 1);
        Quaternion bOnASide = a.dot(b) < 0 ? b.negate() : b;
        assertClose(end, bOnASide, EPS);
    }

    @Property(tries = 1000)
    void turnsAtConstantAngularSpeed(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                     @ForAll(supplier = UnitQuaternions.class) Quaternion b,
                                     @ForAll @Scale(12) @DoubleRange(min = 0, max = 1) double t) {
        Quaternion s = Quaternion.slerp(a, b, t);
        assertThat(s.isUnit(EPS)).isTrue();
        double total = Quaternion.geodesicAngle(a, b);
        assertThat(Quaternion.geodesicAngle(a, s)).isCloseTo(t * total, within(1e-11));
        assertThat(Quaternion.geodesicAngle(s, b)).isCloseTo((1 - t) * total, within(1e-11));
    }

    @Property(tries = 1000)
    void followsTheShortestPath(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                @ForAll(supplier = UnitQuaternions.class) Quaternion b,
                                @ForAll @Scale(12) @DoubleRange(min = 0, max = 1) double t) {
        Quaternion s = Quaternion.slerp(a, b, t);
        // on the 4-D great arc from a to the representative of b on a's side, never through the far side
        assertThat(s.dot(a)).isGreaterThanOrEqualTo(Math.abs(a.dot(b)) - EPS);
        assertThat(Quaternion.geodesicAngle(a, s) + Quaternion.geodesicAngle(s, b))
                .isCloseTo(Quaternion.geodesicAngle(a, b), within(1e-11));
    }

    @Property(tries = 300)
    void nearlyEqualRotationsInterpolateSmoothly(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                                 @ForAll(supplier = GeometryArbitraries.UnitVectors.class) Vec3 axis,
                                                 @ForAll @Scale(12) @DoubleRange(min = -12, max = -8) double log10Angle,
                                                 @ForAll @Scale(12) @DoubleRange(min = 0, max = 1) double t) {
        double angle = Math.pow(10, log10Angle);
        Quaternion b = a.multiply(Quaternion.fromAxisAngle(axis, angle));
        Quaternion s = Quaternion.slerp(a, b, t);
        assertThat(s.isUnit(EPS)).isTrue();
        assertThat(Quaternion.geodesicAngle(a, s)).isCloseTo(t * angle, within(1e-15));
    }
}
