package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;

import java.util.Random;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.evojoint.constraint.JointCases.JointCase;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/** The exact correction of {@link Joint#correct}, on cones and on the irregular concave star. */
class CorrectionProperties {

    @Provide
    Arbitrary<JointCase> joints() {
        return Arbitraries.of(JointCases.ALL);
    }

    @Property(tries = 600)
    void validOrientationsGetTheIdentity(@ForAll("joints") JointCase jc, @ForAll Random rnd) {
        Quaternion q = jc.validOrientation(rnd);
        Correction k = jc.joint().correct(q);
        assertThat(k.valid()).isTrue();
        assertThat(jc.joint().isValid(q)).isTrue();
        assertClose(k.correction(), Quaternion.IDENTITY, 0);
        assertClose(k.corrected(), q, 1e-14);
        assertThat(k.angle()).isZero();
    }

    @Property(tries = 1000)
    void invalidOrientationsAreMovedOntoTheBoundary(@ForAll("joints") JointCase jc,
                                                    @ForAll(supplier = UnitQuaternions.class) Quaternion q) {
        Correction k = jc.joint().correct(q);
        Assume.that(!k.valid());
        assertThat(jc.joint().isValid(q)).isFalse();
        Vec3 moved = jc.joint().endpoint(k.corrected());
        assertThat(jc.constraint().nearestBoundary(moved).distance()).isLessThan(1e-12);
        assertThat(jc.constraint().contains(moved)).isTrue();
        assertThat(jc.joint().isValid(k.corrected())).isTrue();
        assertClose(moved, k.boundary(), 1e-12);
        assertClose(k.endpoint(), jc.joint().endpoint(q), 1e-14);
    }

    @Property(tries = 600)
    void correctingTheCorrectedOrientationIsTheIdentity(@ForAll("joints") JointCase jc,
                                                        @ForAll(supplier = UnitQuaternions.class) Quaternion q) {
        Quaternion corrected = jc.joint().corrected(q);
        Correction again = jc.joint().correct(corrected);
        assertThat(again.valid()).isTrue();
        assertClose(again.correction(), Quaternion.IDENTITY, 0);
        assertClose(again.corrected(), corrected, 1e-14);
    }

    @Property(tries = 1000)
    void correctionIsTheMinimalRotationByTheBoundaryDistance(@ForAll("joints") JointCase jc,
                                                             @ForAll(supplier = UnitQuaternions.class) Quaternion q) {
        Correction k = jc.joint().correct(q);
        Assume.that(!k.valid());
        Quaternion kq = k.correction();
        assertThat(kq.w()).isGreaterThanOrEqualTo(0);
        assertThat(kq.isUnit(1e-14)).isTrue();
        assertThat(k.corrected().dot(q)).isGreaterThanOrEqualTo(0);
        assertClose(k.corrected(), kq.multiply(q), 1e-14);
        assertThat(kq.rotationAngle()).isCloseTo(k.distance(), within(1e-12));
        assertThat(Quaternion.geodesicAngle(q, k.corrected())).isCloseTo(k.distance(), within(1e-12));
        // the boundary distance itself, from the independent search
        Vec3 u = k.endpoint();
        BruteForceBoundary.Result ref = jc.constraint() instanceof PolygonConstraint p
                ? BruteForceBoundary.polygon(p.vertices(), u)
                : BruteForceBoundary.cone(jc.constraint().center(), ((ConeConstraint) jc.constraint()).radius(), u);
        assertThat(k.distance()).isCloseTo(ref.distance(), within(1e-9));
        // minimal: about the axis u x b, which is perpendicular to u
        assertThat(kq.axis().dot(u)).isCloseTo(0, within(1e-9));
        assertClose(kq.rotate(u), k.boundary(), 1e-12);
    }

    /** Given the unit quaternion that {@code correct} works on ({@code q.normalize()}), bit for bit. */
    @Property(tries = 300)
    void allocationFreeCorrectorAgreesExactly(@ForAll("joints") JointCase jc,
                                              @ForAll(supplier = UnitQuaternions.class) Quaternion q) {
        Joint.Corrector corrector = jc.joint().newCorrector();
        double[] out = new double[6];
        boolean valid = corrector.correction(q.normalize().toArray(), 0, out, 2);
        Correction k = jc.joint().correct(q);
        assertThat(valid).isEqualTo(k.valid());
        assertThat(java.util.Arrays.copyOfRange(out, 2, 6)).isEqualTo(k.correction().toArray());
        assertThat(corrector.lastUnique()).isEqualTo(k.unique());
    }

    @Example
    void nonUnitOrientationsAreRefused() {
        Joint joint = JointCases.ALL.get(0).joint();
        assertThatThrownBy(() -> joint.correct(Quaternion.of(1, 1, 0, 0))).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("not a unit quaternion");
        assertThatThrownBy(() -> joint.correct(Quaternion.of(Double.NaN, 0, 0, 0)))
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Example
    void knownConeCorrection() {
        // limb Y turned 50 degrees about Z: 30 degrees outside a 20-degree cone, corrected by -30 degrees about Z
        Joint joint = JointCases.ALL.get(0).joint();
        Quaternion q = Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(50));
        Correction k = joint.correct(q);
        assertThat(k.valid()).isFalse();
        assertThat(k.unique()).isTrue();
        assertThat(k.distance()).isCloseTo(Math.toRadians(30), within(1e-15));
        assertClose(k.correction(), Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(-30)), 1e-15);
        assertClose(k.corrected(), Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(20)), 1e-15);
    }
}
