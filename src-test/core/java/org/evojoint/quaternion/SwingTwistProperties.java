package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;
import static org.evojoint.quaternion.GeometryAssertions.assertSameRotation;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.Scale;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.GeometryArbitraries.UnitVectors;

/** {@code q.swingTwist(a)}: {@code q = swing twist}, twist about a, swing about an axis perpendicular to a. */
class SwingTwistProperties {

    private static final double EPS = 1e-12;

    @Property(tries = 1000)
    void decomposesTheRotation(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                               @ForAll(supplier = UnitVectors.class) Vec3 axis) {
        SwingTwist st = q.swingTwist(axis);
        assertThat(st.swing().isUnit(EPS)).isTrue();
        assertThat(st.twist().isUnit(EPS)).isTrue();
        assertClose(st.swing().multiply(st.twist()), q, EPS);
    }

    @Property(tries = 1000)
    void twistIsAboutTheAxisAndSwingIsPerpendicular(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                                                     @ForAll(supplier = UnitVectors.class) Vec3 axis) {
        SwingTwist st = q.swingTwist(axis);
        assertThat(st.twist().vector().cross(axis).norm()).isCloseTo(0, within(EPS));
        assertThat(st.swing().vector().dot(axis)).isCloseTo(0, within(EPS));
    }

    @Property(tries = 1000)
    void swingMovesTheAxisExactlyAsTheRotationDoes(@ForAll(supplier = UnitQuaternions.class) Quaternion q,
                                                   @ForAll(supplier = UnitVectors.class) Vec3 axis) {
        SwingTwist st = q.swingTwist(axis);
        assertClose(st.swing().rotate(axis), q.rotate(axis), EPS);
        assertClose(st.twist().rotate(axis), axis, EPS);
    }

    @Property(tries = 500)
    void recoversAKnownSwingAndTwist(@ForAll(supplier = UnitVectors.class) Vec3 axis,
                                     @ForAll @Scale(12) @DoubleRange(min = 0, max = 6.283185) double swingDirection,
                                     @ForAll @Scale(12) @DoubleRange(min = 0, max = 3.1) double swingAngle,
                                     @ForAll @Scale(12) @DoubleRange(min = -3.1, max = 3.1) double twistAngle) {
        Vec3[] f = Sampling.frame(axis);
        Vec3 swingAxis = f[0].times(Math.cos(swingDirection)).plus(f[1].times(Math.sin(swingDirection)));
        Quaternion swing = Quaternion.fromAxisAngle(swingAxis, swingAngle);
        Quaternion twist = Quaternion.fromAxisAngle(axis, twistAngle);
        SwingTwist st = swing.multiply(twist).swingTwist(axis);
        assertSameRotation(st.swing(), swing, 1e-10);
        assertSameRotation(st.twist(), twist, 1e-10);
        assertThat(st.twistAngle(axis)).isCloseTo(twistAngle, within(1e-10));
    }
}
