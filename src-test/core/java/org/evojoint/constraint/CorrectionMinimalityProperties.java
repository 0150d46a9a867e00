package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Assume;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.evojoint.constraint.JointCases.JointCase;
import org.evojoint.quaternion.GeometryArbitraries.UnitQuaternions;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * The corrected orientation is the valid orientation nearest to q in SO(3): among many random rotations p near q
 * (left-multiplied offsets, so geodesicAngle(p, q) is the offset's angle), no valid one is nearer than q'.
 */
class CorrectionMinimalityProperties {

    private static final int SAMPLES = 4000;

    @Provide
    Arbitrary<JointCase> joints() {
        return Arbitraries.of(JointCases.ALL);
    }

    private static Vec3 randomAxis(Random rnd) {
        double z = 2 * rnd.nextDouble() - 1, phi = 2 * Math.PI * rnd.nextDouble(), r = Math.sqrt(1 - z * z);
        return new Vec3(r * Math.cos(phi), r * Math.sin(phi), z);
    }

    @Property(tries = 200)
    void noValidOrientationIsNearerThanTheCorrectedOne(@ForAll("joints") JointCase jc,
                                                       @ForAll(supplier = UnitQuaternions.class) Quaternion q,
                                                       @ForAll Random rnd) {
        Correction k = jc.joint().correct(q);
        Assume.that(!k.valid());
        double best = Quaternion.geodesicAngle(k.corrected(), q);
        double reach = best + 0.3;
        int valid = 0;
        double nearestValid = Double.POSITIVE_INFINITY;
        for (int i = 0; i < SAMPLES; i++) {
            Quaternion p;
            if (i % 4 == 0) { // densify around q', where the nearest valid orientations are
                p = Quaternion.fromAxisAngle(randomAxis(rnd), 0.05 * rnd.nextDouble()).multiply(k.corrected());
            } else {
                p = Quaternion.fromAxisAngle(randomAxis(rnd), reach * rnd.nextDouble()).multiply(q);
            }
            double angle = Quaternion.geodesicAngle(p, q);
            if (angle > reach || !jc.joint().isValid(p)) {
                continue;
            }
            valid++;
            nearestValid = Math.min(nearestValid, angle);
        }
        assertThat(valid).as("valid samples (the check must not be vacuous)").isGreaterThan(20);
        assertThat(nearestValid).as("nearest valid sample vs q'").isGreaterThanOrEqualTo(best - 1e-9);
        assertThat(nearestValid).as("samples reach the optimum").isLessThan(best + 0.05);
    }
}
