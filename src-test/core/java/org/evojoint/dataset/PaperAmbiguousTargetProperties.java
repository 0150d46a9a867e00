package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.LongRange;

/**
 * Fact (e) of issue 8: in the paper's ambiguous datasets invalid rotations were corrected "to the closer of two
 * boundaries, one on either side of the hypersphere". An invalid rotation has two nearest valid quaternions,
 * {@code q'} and {@code -q'}; the 4-D distances from {@code q} are {@code sqrt(2 - 2 <q, q'>)} and
 * {@code sqrt(2 + 2 <q, q'>)}, so the closer is the one on the input's side. The {@code corrected} target, with
 * inputs as sampled by the paper sampler above 90 degrees (both sides present), is that closer boundary point;
 * here it is checked against the boundary point worked out independently on the cone.
 */
class PaperAmbiguousTargetProperties {

    @Property(tries = 20)
    void correctedTargetIsTheCloserOfTheTwoBoundaries(@ForAll @DoubleRange(min = 95, max = 170) double radiusDeg,
                                                      @ForAll @LongRange(min = 1) long seed) {
        Vec3 c = Vec3.Y;
        Joint joint = Fixtures.cone(c, radiusDeg);
        PatternSet set = DatasetGenerator.generate(joint, DatasetSpec.builder().sampler(new SamplerSpec.Paper(2))
                .splits(400, 0, 0).target(TargetKind.CORRECTED).seed(seed).build()).train();
        double r = Math.toRadians(radiusDeg);
        int otherSide = 0;
        for (int i = 0; i < set.size(); i++) {
            Quaternion q = set.input(i);
            if (set.valid(i)) {
                assertThat(set.target(i).dot(q)).isCloseTo(1, within(1e-9));
                continue;
            }
            // the nearest point of the cone's rim: turn u towards c in their plane, to the angle r from c
            Vec3 u = q.rotate(c);
            Vec3 side = u.minus(c.times(u.dot(c))).normalize();
            Vec3 b = c.times(Math.cos(r)).plus(side.times(Math.sin(r)));
            Quaternion boundary = Quaternion.fromAxisAngle(u.cross(b).normalize(), u.angleTo(b)).multiply(q);
            Quaternion closer = q.minus(boundary).norm() <= q.plus(boundary).norm() ? boundary : boundary.negate();
            Quaternion t = set.target(i);
            assertThat(new double[] {t.w(), t.x(), t.y(), t.z()}).containsExactly(
                    new double[] {closer.w(), closer.x(), closer.y(), closer.z()}, within(1e-9));
            assertThat(t.rotate(c).angleTo(c)).isCloseTo(r, within(1e-9));
            otherSide += q.w() < 0 ? 1 : 0;
            assertThat(t.w() < 0).isEqualTo(q.w() < 0); // a swing's closer boundary is on the input's side
        }
        assertThat(otherSide).isPositive();
    }
}
