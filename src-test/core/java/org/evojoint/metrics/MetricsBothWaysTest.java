package org.evojoint.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The endpoint (Pythagorean) error and the 4-D quaternion distance, each raw and normalised, against values
 * worked out by hand for one pattern at a time: the identity orientation of a limb along Y (inside a 20-degree
 * cone, so its target correction is the identity too), and one invalid orientation.
 */
class MetricsBothWaysTest {

    private static final Vec3 AXIS = Vec3.Y;
    private static final double EPS = 1e-12;
    private static final double H = Math.sqrt(0.5);

    /** One pattern: input the identity, target the identity (valid). */
    private static final PatternSet IDENTITY = PatternSet.of(
            new double[][] {{1}, {0}, {0}, {0}}, new double[][] {{1}, {0}, {0}, {0}}, new boolean[] {true});

    private static ErrorReport one(PatternSet set, double w, double x, double y, double z) {
        return Metrics.evaluate(set, new double[][] {{w}, {x}, {y}, {z}}, TargetKind.CORRECTION, AXIS,
                Metrics.DEFAULT_THRESHOLD_DEG);
    }

    @Test
    void twiceTheIdentityIsExactOnceNormalisedAndOffByItsLengthRaw() {
        ErrorReport r = one(IDENTITY, 2, 0, 0, 0);

        assertThat(r.meanPythagorean()).isCloseTo(0, within(EPS));
        assertThat(r.meanDistance4d()).isCloseTo(0, within(EPS));
        // |(2,0,0,0) - (1,0,0,0)| = 1; the sandwich scales the limb (0,1,0) by |o|^2 = 4: |(0,4,0) - (0,1,0)| = 3
        assertThat(r.meanDistance4dRaw()).isCloseTo(1, within(EPS));
        assertThat(r.meanPythagoreanRaw()).isCloseTo(3, within(EPS));
        assertThat(r.maxPythagoreanRaw()).isCloseTo(3, within(EPS));
        assertThat(r.maxDistance4dRaw()).isCloseTo(1, within(EPS));
    }

    @Test
    void aTwistAboutTheLimbMovesNoEndpointButIsA4dError() {
        ErrorReport r = one(IDENTITY, H, 0, H, 0); // 90 degrees about Y

        assertThat(r.meanPythagorean()).isCloseTo(0, within(EPS));
        assertThat(r.meanPythagoreanRaw()).isCloseTo(0, within(EPS));
        // |(H - 1, 0, H, 0)| = sqrt(2 - sqrt 2) = 2 sin(22.5 deg)
        assertThat(r.meanDistance4d()).isCloseTo(Math.sqrt(2 - Math.sqrt(2)), within(EPS));
        assertThat(r.meanDistance4dRaw()).isCloseTo(Math.sqrt(2 - Math.sqrt(2)), within(EPS));
    }

    @Test
    void aSwingErrorMovesTheEndpointBy2SinHalfAngleAndThe4dDistanceBy2SinQuarterAngle() {
        ErrorReport r = one(IDENTITY, H, 0, 0, H); // 90 degrees about Z: Y goes to -X

        assertThat(r.meanPythagorean()).isCloseTo(Math.sqrt(2), within(EPS)); // |(-1,0,0) - (0,1,0)|
        assertThat(r.meanPythagoreanRaw()).isCloseTo(Math.sqrt(2), within(EPS));
        assertThat(r.meanDistance4d()).isCloseTo(Math.sqrt(2 - Math.sqrt(2)), within(EPS));
        // the endpoint figure is 2 sin(45) / (2 sin(22.5)) = 1.848 times the 4-D one here
        assertThat(r.meanPythagorean() / r.meanDistance4d()).isCloseTo(1.8478, within(1e-4));
    }

    @Test
    void theNegatedTargetIsTheSameRotationSoTheNearerSignCounts() {
        ErrorReport r = one(IDENTITY, -0.5, 0, 0, 0);

        assertThat(r.meanDistance4d()).isCloseTo(0, within(EPS)); // unit: (-1,0,0,0) is -t
        assertThat(r.meanDistance4dRaw()).isCloseTo(0.5, within(EPS)); // |o + t| = 0.5 < |o - t| = 1.5
        assertThat(r.meanPythagoreanRaw()).isCloseTo(0.75, within(EPS)); // limb scaled by 0.25
        assertThat(r.meanPythagorean()).isCloseTo(0, within(EPS));
    }

    @Test
    void anInvalidPatternsRawErrorsComposeTheOutputWithTheInput() {
        Joint joint = new Joint(Limb.along(AXIS), ConeConstraint.ofDegrees(AXIS, 20));
        Quaternion q = Quaternion.fromAxisAngle(Vec3.Z, Math.toRadians(50));
        Correction c = joint.correct(q);
        double[] k = c.correction().toArray(), qa = q.toArray();
        PatternSet set = PatternSet.of(new double[][] {{qa[0]}, {qa[1]}, {qa[2]}, {qa[3]}},
                new double[][] {{k[0]}, {k[1]}, {k[2]}, {k[3]}}, new boolean[] {c.valid()});

        ErrorReport r = one(set, 3 * k[0], 3 * k[1], 3 * k[2], 3 * k[3]);

        assertThat(c.valid()).isFalse();
        assertThat(r.meanPythagorean()).isCloseTo(0, within(EPS));
        assertThat(r.meanDistance4d()).isCloseTo(0, within(EPS));
        assertThat(r.meanDistance4dRaw()).isCloseTo(2, within(EPS)); // |3k - k| = 2
        assertThat(r.meanPythagoreanRaw()).isCloseTo(8, within(1e-11)); // (3k q) v (3k q)* = 9 e: |9e - e| = 8
    }

    @Test
    void meansAndMaximaOverTwoPatterns() {
        PatternSet two = PatternSet.of(new double[][] {{1, 1}, {0, 0}, {0, 0}, {0, 0}},
                new double[][] {{1, 1}, {0, 0}, {0, 0}, {0, 0}}, new boolean[] {true, true});
        ErrorReport r = Metrics.evaluate(two, new double[][] {{2, H}, {0, 0}, {0, 0}, {0, H}},
                TargetKind.CORRECTION, AXIS, Metrics.DEFAULT_THRESHOLD_DEG);

        assertThat(r.meanPythagoreanRaw()).isCloseTo((3 + Math.sqrt(2)) / 2, within(EPS));
        assertThat(r.maxPythagoreanRaw()).isCloseTo(3, within(EPS));
        assertThat(r.meanDistance4d()).isCloseTo(Math.sqrt(2 - Math.sqrt(2)) / 2, within(EPS));
        assertThat(r.maxDistance4dRaw()).isCloseTo(1, within(EPS));
    }

    @Test
    void distance4dTakesTheNearerOfPlusAndMinusTheTarget() {
        assertThat(Metrics.distance4d(new double[] {0, 1, 0, 0}, 0, -1, 0, 0)).isCloseTo(0, within(EPS));
        assertThat(Metrics.distance4d(new double[] {1, 0, 0, 0}, 0, 1, 0, 0)).isCloseTo(Math.sqrt(2), within(EPS));
        assertThat(Metrics.distance4d(new double[] {0.6, 0.8, 0, 0}, -1, 0, 0, 0))
                .isCloseTo(Math.sqrt(0.4 * 0.4 + 0.8 * 0.8), within(EPS));
    }
}
