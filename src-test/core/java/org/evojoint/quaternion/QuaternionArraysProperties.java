package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;

import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.evojoint.quaternion.GeometryArbitraries.AnyQuaternions;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.GeometryArbitraries.UnitVectors;

/** The allocation-free variants give bit-for-bit the object API's answers. */
class QuaternionArraysProperties {

    /** Bitwise equality (distinguishes -0.0 from 0.0, as {@link java.util.Arrays#equals(double[], double[])}). */
    private static void assertBits(double[] actual, double[] expected) {
        assertThat(actual).as("bitwise").isEqualTo(expected);
        for (int i = 0; i < actual.length; i++) {
            assertThat(Double.doubleToRawLongBits(actual[i])).as("component %d", i)
                    .isEqualTo(Double.doubleToRawLongBits(expected[i]));
        }
    }

    @Property(tries = 500)
    void multiplyMatches(@ForAll(supplier = AnyQuaternions.class) Quaternion a,
                         @ForAll(supplier = AnyQuaternions.class) Quaternion b) {
        double[] buf = new double[12];
        a.into(buf, 1);
        b.into(buf, 6);
        QuaternionArrays.multiply(buf, 1, buf, 6, buf, 8);
        double[] expected = a.multiply(b).toArray();
        assertBits(Arrays.copyOfRange(buf, 8, 12), expected);

        double[] scalar = new double[4];
        QuaternionArrays.multiply(a.w(), a.x(), a.y(), a.z(), b.w(), b.x(), b.y(), b.z(), scalar, 0);
        assertBits(scalar, expected);
    }

    @Property(tries = 300)
    void multiplyMayWriteOverItsInputs(@ForAll(supplier = AnyQuaternions.class) Quaternion a,
                                       @ForAll(supplier = AnyQuaternions.class) Quaternion b) {
        double[] expected = a.multiply(b).toArray();
        double[] x = a.toArray(), y = b.toArray();
        QuaternionArrays.multiply(x, 0, y, 0, x, 0);
        assertBits(x, expected);
        x = a.toArray();
        QuaternionArrays.multiply(x, 0, y, 0, y, 0);
        assertBits(y, expected);
    }

    @Property(tries = 500)
    void rotateMatches(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                       @ForAll(supplier = UnitVectors.class) Vec3 v) {
        double[] out = new double[5];
        QuaternionArrays.rotate(q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z(), out, 2);
        assertBits(Arrays.copyOfRange(out, 2, 5), q.rotate(v).toArray());
    }

    @Property(tries = 500)
    void normalizeInPlaceMatches(@ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        Assume.that(q.norm() > 0);
        double[] buf = new double[6];
        q.into(buf, 2);
        double norm = QuaternionArrays.normalizeInPlace(buf, 2);
        assertThat(Double.doubleToRawLongBits(norm)).isEqualTo(Double.doubleToRawLongBits(q.norm()));
        assertBits(Arrays.copyOfRange(buf, 2, 6), q.normalize().toArray());
    }

    @Property(tries = 500)
    void geodesicAngleMatches(@ForAll(supplier = UnitQuaternions.class) Quaternion a,
                              @ForAll(supplier = UnitQuaternions.class) Quaternion b) {
        double arrays = QuaternionArrays.geodesicAngle(a.w(), a.x(), a.y(), a.z(), b.w(), b.x(), b.y(), b.z());
        assertThat(Double.doubleToRawLongBits(arrays))
                .isEqualTo(Double.doubleToRawLongBits(Quaternion.geodesicAngle(a, b)));
    }

    @Property(tries = 500)
    void betweenMatches(@ForAll(supplier = UnitVectors.class) Vec3 f, @ForAll(supplier = UnitVectors.class) Vec3 t) {
        double[] out = new double[7];
        QuaternionArrays.between(f.x(), f.y(), f.z(), t.x(), t.y(), t.z(), out, 3);
        assertBits(Arrays.copyOfRange(out, 3, 7), Quaternion.between(f, t).toArray());
    }

    @Property(tries = 100)
    void betweenOfOppositeDirectionsMatches(@ForAll(supplier = UnitVectors.class) Vec3 f) {
        double[] out = new double[4];
        Vec3 t = f.negate();
        QuaternionArrays.between(f.x(), f.y(), f.z(), t.x(), t.y(), t.z(), out, 0);
        assertBits(out, Quaternion.between(f, t).toArray());
    }

    @Property(tries = 100)
    void readAndWriteRoundTrip(@ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        double[] buf = new double[9];
        q.into(buf, 5);
        assertThat(Quaternion.of(buf, 5)).isEqualTo(q);
    }

    @Example
    void normalizeInPlaceLeavesZeroAndNanUnchanged() {
        double[] zero = {0, 0, 0, 0};
        assertThat(QuaternionArrays.normalizeInPlace(zero, 0)).isZero();
        assertThat(zero).containsExactly(0, 0, 0, 0);
        double[] nan = {1, Double.NaN, 0, 0};
        assertThat(QuaternionArrays.normalizeInPlace(nan, 0)).isNaN();
        assertThat(nan[0]).isEqualTo(1);
        assertThat(nan[1]).isNaN();
    }
}
