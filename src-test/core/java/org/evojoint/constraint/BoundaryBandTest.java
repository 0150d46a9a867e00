package org.evojoint.constraint;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.SplittableRandom;

import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.PatternSet;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * What {@code dataset.boundaryShare} relies on: the distance to the nearest boundary point is the distance to the
 * boundary for valid directions as well as for invalid ones, for both constraint types, and the corrector reports
 * it; and a concave polygon's focused training split, checked against the independent {@link BruteForceBoundary}.
 */
class BoundaryBandTest {

    @Test
    void theDistanceIsTheBoundarysOnBothSidesForAConcavePolygonAndItsComplement() {
        List<Vec3> star = Shapes.irregularStar(Shapes.OBLIQUE);
        for (Vec3 centre : new Vec3[] {Shapes.OBLIQUE, Shapes.OBLIQUE.negate()}) {
            PolygonConstraint p = PolygonConstraint.of(centre, star);
            agreeOnBothSides(p, u -> BruteForceBoundary.polygon(star, u).distance(), 61);
        }
    }

    @Test
    void theDistanceIsTheBoundarysOnBothSidesForCones() {
        for (double r : new double[] {40, 90, 140}) {
            Vec3 c = new Vec3(0.2, -0.7, 0.4).normalize();
            ConeConstraint cone = ConeConstraint.ofDegrees(c, r);
            agreeOnBothSides(cone, u -> BruteForceBoundary.cone(c, Math.toRadians(r), u).distance(), 62);
        }
    }

    private interface Reference {
        double distance(Vec3 u);
    }

    /** Random directions, split by validity: the production distance is the reference's on each side. */
    private static void agreeOnBothSides(Constraint constraint, Reference reference, long seed) {
        SplittableRandom rnd = new SplittableRandom(seed);
        int valid = 0, invalid = 0;
        for (int i = 0; i < 300; i++) {
            Vec3 u = Sampling.unitVector(rnd);
            double got = constraint.nearestBoundary(u).distance();
            assertThat(got).as("%s, %s (%s)", constraint, u, constraint.contains(u) ? "valid" : "invalid")
                    .isCloseTo(reference.distance(u), within(1e-9));
            if (constraint.contains(u)) {
                valid++;
            } else {
                invalid++;
            }
        }
        assertThat(valid).as("valid directions compared").isGreaterThan(15);
        assertThat(invalid).as("invalid directions compared").isGreaterThan(15);
    }

    @Test
    void theCorrectorReportsTheDistanceOfValidAndInvalidOrientations() {
        PolygonConstraint p = PolygonConstraint.of(Vec3.Y, Shapes.irregularStar(Vec3.Y));
        Joint joint = new Joint(Limb.along(Vec3.Z), p);
        Joint.Corrector corrector = joint.newCorrector();
        SplittableRandom rnd = new SplittableRandom(63);
        double[] q = new double[4], k = new double[4];
        boolean[] seen = new boolean[2];
        for (int i = 0; i < 200; i++) {
            Quaternion r = Sampling.rotation(rnd);
            r.into(q, 0);
            boolean valid = corrector.correction(q, 0, k, 0);
            seen[valid ? 1 : 0] = true;
            assertThat(corrector.lastDistance()).isEqualTo(joint.nearestBoundaryPoint(r).distance());
        }
        assertThat(seen).containsOnly(true);
    }

    @Test
    void aConcavePolygonsTrainingSplitHasExactlyTheShareWithinTheBandByTheReference() {
        List<Vec3> star = Shapes.irregularStar(Vec3.Y);
        Joint joint = new Joint(Limb.along(Vec3.Y), PolygonConstraint.of(Vec3.Y, star));
        double bandDeg = 6, share = 0.4;
        DatasetSpec spec = DatasetSpec.builder().splits(300, 50, 50).seed(21)
                .boundaryFocus(new BoundaryFocus(share, bandDeg)).build();
        PatternSet train = DatasetGenerator.generate(joint, spec).train();

        int near = 0, valid = 0;
        for (int i = 0; i < train.size(); i++) {
            double d = Math.toDegrees(BruteForceBoundary.polygon(star, joint.endpoint(train.input(i))).distance());
            // every near pattern's distance is below the band and every other's above, clear of rounding
            assertThat(Math.abs(d - bandDeg)).as("pattern %d at %s deg", i, d).isGreaterThan(1e-6);
            near += d <= bandDeg ? 1 : 0;
            valid += train.valid(i) ? 1 : 0;
        }
        assertThat(near).isEqualTo(120);
        assertThat(valid).as("both classes among the patterns").isBetween(1, 299);
        assertThat(spec.boundaryFocus().orElseThrow().countNear(joint, train)).isEqualTo(120);

        Dataset natural = DatasetGenerator.generate(joint, spec.toBuilder().noBoundaryFocus().build());
        int naturalNear = spec.boundaryFocus().orElseThrow().countNear(joint, natural.train());
        assertThat(naturalNear).as("the sampler's own share differs, so the focus did something").isNotEqualTo(120);
    }
}
