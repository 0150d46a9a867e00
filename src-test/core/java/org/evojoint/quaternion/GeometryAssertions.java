package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

/** Tolerance assertions on quaternions and vectors that print both values when they fail. */
public final class GeometryAssertions {

    private GeometryAssertions() {
    }

    /** Component-wise {@code |actual - expected| <= eps} (q and -q are different here). */
    public static void assertClose(Quaternion actual, Quaternion expected, double eps) {
        assertThat(actual.equals(expected, eps))
                .as("expected %s within %s of %s (max difference %s)", actual, eps, expected,
                        maxDifference(actual, expected))
                .isTrue();
    }

    public static void assertClose(Vec3 actual, Vec3 expected, double eps) {
        assertThat(actual.equals(expected, eps))
                .as("expected %s within %s of %s (distance %s)", actual, eps, expected, actual.distanceTo(expected))
                .isTrue();
    }

    /** The same rotation: {@code actual} is {@code expected} or {@code -expected}, component-wise within eps. */
    public static void assertSameRotation(Quaternion actual, Quaternion expected, double eps) {
        Quaternion e = actual.dot(expected) < 0 ? expected.negate() : expected;
        assertClose(actual, e, eps);
    }

    public static void assertAngle(double actual, double expected, double eps) {
        assertThat(actual).isCloseTo(expected, within(eps));
    }

    private static double maxDifference(Quaternion a, Quaternion b) {
        return Math.max(Math.max(Math.abs(a.w() - b.w()), Math.abs(a.x() - b.x())),
                Math.max(Math.abs(a.y() - b.y()), Math.abs(a.z() - b.z())));
    }
}
