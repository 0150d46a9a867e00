package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.GeometryArbitraries.UnitVectors;

/** The geodesic angle {@code 2 acos |<a, b>|} between rotations. */
class GeodesicAngleProperties {

    @Property(tries = 500)
    void isSymmetricAndSignInvariant(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                     @ForAll(supplier = UnitQuaternions.class) Quaternion b) {
        double d = Quaternion.geodesicAngle(a, b);
        assertThat(d).isBetween(0.0, Math.PI);
        assertThat(Quaternion.geodesicAngle(b, a)).isCloseTo(d, within(1e-15));
        assertThat(Quaternion.geodesicAngle(a, b.negate())).isCloseTo(d, within(1e-15));
        assertThat(Quaternion.geodesicAngle(a.negate(), b)).isCloseTo(d, within(1e-15));
        assertThat(a.angleTo(b)).isEqualTo(d);
    }

    @Property(tries = 1000)
    void satisfiesTheTriangleInequality(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                        @ForAll(supplier = UnitQuaternions.class) Quaternion b,
                                        @ForAll(supplier = UnitQuaternions.class) Quaternion c) {
        assertThat(Quaternion.geodesicAngle(a, c))
                .isLessThanOrEqualTo(Quaternion.geodesicAngle(a, b) + Quaternion.geodesicAngle(b, c) + 1e-12);
    }

    @Property(tries = 1000)
    void equalsTwiceTheArccosineOfTheAbsoluteDot(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                                 @ForAll(supplier = UnitQuaternions.class) Quaternion b) {
        double expected = 2 * Math.acos(Math.min(1, Math.abs(a.dot(b))));
        Assume.that(expected > 1e-3);
        assertThat(Quaternion.geodesicAngle(a, b)).isCloseTo(expected, within(1e-9));
    }

    @Property(tries = 500)
    void isTheRotationAngleOfTheRelativeRotation(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                                 @ForAll(supplier = UnitQuaternions.class) Quaternion b) {
        assertThat(Quaternion.geodesicAngle(a, b)).isCloseTo(a.conjugate().multiply(b).rotationAngle(), within(1e-12));
    }

    @Property(tries = 500)
    void staysAccurateForTinyAngles(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                                    @ForAll(supplier = UnitVectors.class) Vec3 axis,
                                    @ForAll @Scale(12) @DoubleRange(min = -11, max = -9) double log10Angle) {
        double angle = Math.pow(10, log10Angle);
        Quaternion r = Quaternion.fromAxisAngle(axis, angle);
        // from the identity the small rotation's components are exact to rounding: full relative accuracy
        assertThat(Quaternion.geodesicAngle(Quaternion.IDENTITY, r)).isCloseTo(angle, within(1e-13 * angle));
        assertThat(Quaternion.geodesicAngle(r, r.negate())).isCloseTo(0, within(1e-25));
        // a rotated copy: b's components carry ~1e-16 absolute rounding, i.e. ~1e-6 relative of a 1e-10 angle;
        // 2 acos |<a, b>| would return 0 here
        Quaternion b = a.multiply(r);
        assertThat(Quaternion.geodesicAngle(a, b)).isCloseTo(angle, within(2e-5 * angle));
        assertThat(Quaternion.geodesicAngle(a, b.negate())).isCloseTo(angle, within(2e-5 * angle));
    }

    @Example
    void neverExceedsPiForRotationsAHalfTurnApart() {
        // found by the range check above: <a, b> = 0 exactly, and the result came out one ulp above pi
        Quaternion a = Quaternion.of(-1e-12, -1e-12, -1, -1e-12).normalize();
        Quaternion b = Quaternion.of(-0.7071067811865475, 0, 0, 0.7071067811865475);
        assertThat(Quaternion.geodesicAngle(a, b)).isLessThanOrEqualTo(Math.PI).isGreaterThan(Math.PI - 1e-15);
        java.util.SplittableRandom rnd = new java.util.SplittableRandom(5);
        for (int i = 0; i < 100_000; i++) {
            Quaternion p = Sampling.rotation(rnd);
            Quaternion orthogonal = Quaternion.of(-p.x(), p.w(), -p.z(), p.y()); // <p, orthogonal> = 0
            assertThat(Quaternion.geodesicAngle(p, orthogonal)).isLessThanOrEqualTo(Math.PI);
        }
    }

    @Example
    void knownAngles() {
        Quaternion q = Quaternion.fromAxisAngle(Vec3.Z, 2.0);
        assertThat(Quaternion.geodesicAngle(Quaternion.IDENTITY, q)).isCloseTo(2.0, within(1e-15));
        assertThat(Quaternion.geodesicAngle(q, q)).isZero();
        // 3 rad one way is 2 pi - 3 rad the other way
        Quaternion r = Quaternion.fromAxisAngle(Vec3.Z, -3.0);
        assertThat(Quaternion.geodesicAngle(Quaternion.fromAxisAngle(Vec3.Z, 1.0), r))
                .isCloseTo(2 * Math.PI - 4.0, within(1e-14));
    }
}
