package org.evojoint.dataset;

import java.util.OptionalDouble;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/** Joints and dataset specifications shared by the dataset tests. */
final class Fixtures {

    /** The paper's regular joint: a 20-degree cone about the limb axis Y. */
    static final Joint CONE_20 = cone(Vec3.Y, 20);

    private Fixtures() {
    }

    static Joint cone(Vec3 axis, double radiusDeg) {
        return new Joint(Limb.along(axis), ConeConstraint.ofDegrees(axis, radiusDeg));
    }

    static DatasetSpec spec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                            TargetKind target, long seed) {
        return new DatasetSpec(sampler, train, validation, test, hemisphere, target, OptionalDouble.empty(), seed);
    }

    static DatasetSpec swing(int train, int validation, int test, long seed) {
        return spec(new SamplerSpec.Swing(), train, validation, test, HemisphereMode.AS_SAMPLED,
                TargetKind.CORRECTION, seed);
    }

    static DatasetSpec balanced(int train, int validation, int test, double share, long seed) {
        return new DatasetSpec(new SamplerSpec.Swing(), train, validation, test, HemisphereMode.AS_SAMPLED,
                TargetKind.CORRECTION, OptionalDouble.of(share), seed);
    }

    static int negativeW(PatternSet set) {
        int k = 0;
        for (int i = 0; i < set.size(); i++) {
            if (set.input(i).w() < 0) {
                k++;
            }
        }
        return k;
    }

    static double dot(Quaternion a, Vec3 v) {
        return a.x() * v.x() + a.y() * v.y() + a.z() * v.z();
    }
}
