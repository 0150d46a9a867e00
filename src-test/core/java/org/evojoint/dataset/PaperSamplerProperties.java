package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.LongRange;

/**
 * The paper's dataset facts (a) to (d) of issue 8, as the {@code paper} sampler reproduces them (the measurements
 * and the tolerances are in docs/paper-datasets.md). The sampler is evojoint's construction; the facts are the
 * paper's.
 */
class PaperSamplerProperties {

    private static final Vec3[] AXES = {Vec3.X, Vec3.Y, Vec3.Z};

    private static Dataset paper(Joint joint, int train, HemisphereMode hemisphere, long seed) {
        return DatasetGenerator.generate(joint, DatasetSpec.builder().sampler(new SamplerSpec.Paper(2))
                .splits(train, 0, 0).hemisphere(hemisphere).seed(seed).build());
    }

    /**
     * The contribution population variance that the uncentred PCA of swings uniform in angle on
     * {@code [0, R]} tends to: the second moment of {@code w} is {@code m = 1/2 + sin(R) / (2R)}, the other
     * {@code 1 - m} is shared by the two directions perpendicular to the limb, the fourth is 0.
     */
    static double expectedUncentredVariance(double radiusDeg) {
        double big = Math.min(2 * Math.PI, 2 * Math.toRadians(radiusDeg));
        double m = 0.5 + Math.sin(big) / (2 * big);
        double w = 100 * m, side = 50 * (1 - m);
        return ((w - 25) * (w - 25) + 2 * (side - 25) * (side - 25) + 625) / 4;
    }

    /** (a): every pattern has no component along the limb, so the fourth eigenvalue is zero in both conventions. */
    @Property(tries = 30)
    void fourthEigenvalueIsZero(@ForAll @DoubleRange(min = 5, max = 175) double radiusDeg,
                                @ForAll @IntRange(min = 0, max = 2) int axis, @ForAll @LongRange(min = 1) long seed) {
        PatternSet set = paper(Fixtures.cone(AXES[axis], radiusDeg), 500, HemisphereMode.AS_SAMPLED, seed).train();
        for (PcaConvention c : PcaConvention.values()) {
            Pca pca = Pca.of(set, c);
            double trace = pca.eigenvalues()[0] + pca.eigenvalues()[1] + pca.eigenvalues()[2];
            assertThat(Math.abs(pca.eigenvalues()[3])).isLessThanOrEqualTo(1e-12 * trace);
            assertThat(pca.contributions()[3]).isLessThan(1e-10);
        }
        for (int i = 0; i < set.size(); i++) {
            assertThat(Fixtures.dot(set.input(i), AXES[axis])).isCloseTo(0, within(1e-15));
        }
    }

    /**
     * (b): the uncentred PCA follows the radius, as {@link #expectedUncentredVariance}; 2,000 patterns give a
     * standard deviation of at most about 10 (measured: 14.5 at 1,000 patterns and 90 degrees, 5.5 at 20 and
     * 120 degrees), so 50 is five of them.
     */
    @Property(tries = 25)
    void uncentredVarianceFollowsTheRadius(@ForAll @DoubleRange(min = 5, max = 170) double radiusDeg,
                                           @ForAll @LongRange(min = 1) long seed) {
        Pca pca = Pca.of(paper(Fixtures.cone(Vec3.Y, radiusDeg), 2000, HemisphereMode.AS_SAMPLED, seed).train(),
                PcaConvention.UNCENTRED);
        assertThat(pca.contributionPopulationVariance()).isCloseTo(expectedUncentredVariance(radiusDeg),
                within(50.0));
    }

    /**
     * (c): at a 90-degree radius the uncentred population variance tends to 312.5 whatever the limb alignment;
     * over 200 seeds of 1,000 patterns it measured 312.2 with a standard deviation of 14.5 (2.5 to 97.5 per cent:
     * 287 to 346), the band that holds Table II's 311.0, 311.4 and 317.2. Here: within four deviations.
     */
    @Property(tries = 30)
    void tableTwoVarianceAtNinetyDegrees(@ForAll @IntRange(min = 0, max = 2) int axis,
                                         @ForAll @LongRange(min = 1) long seed) {
        Pca pca = Pca.of(paper(Fixtures.cone(AXES[axis], 90), 1000, HemisphereMode.AS_SAMPLED, seed).train(),
                PcaConvention.UNCENTRED);
        assertThat(expectedUncentredVariance(90)).isCloseTo(312.5, within(1e-9));
        assertThat(pca.contributionPopulationVariance()).isBetween(312.5 - 58, 312.5 + 58);
    }

    /**
     * (c): the construction is symmetric under a relabelling of the axes, so one seed gives the same eigenvalues
     * for limb alignments X, Y and Z: Table II's differences are those of different draws, not of the alignment.
     */
    @Property(tries = 20)
    void alignmentDoesNotChangeTheEigenvalues(@ForAll @DoubleRange(min = 5, max = 175) double radiusDeg,
                                              @ForAll @LongRange(min = 1) long seed) {
        double[] y = Pca.of(paper(Fixtures.cone(Vec3.Y, radiusDeg), 300, HemisphereMode.AS_SAMPLED, seed).train(),
                PcaConvention.UNCENTRED).eigenvalues();
        for (Vec3 a : new Vec3[] {Vec3.X, Vec3.Z}) {
            double[] other = Pca.of(paper(Fixtures.cone(a, radiusDeg), 300, HemisphereMode.AS_SAMPLED, seed)
                    .train(), PcaConvention.UNCENTRED).eigenvalues();
            assertThat(other).containsExactly(y, within(1e-12));
        }
    }

    /**
     * (d): below a 90-degree radius the joint simulation never reaches the other side of the hypersphere, so the
     * ambiguous (as sampled) and non-ambiguous (canonical) datasets are the same and so are their PCAs.
     */
    @Property(tries = 30)
    void noOtherSideUpToNinetyDegrees(@ForAll @DoubleRange(min = 5, max = 90) double radiusDeg,
                                      @ForAll @IntRange(min = 0, max = 2) int axis,
                                      @ForAll @LongRange(min = 1) long seed) {
        Joint joint = Fixtures.cone(AXES[axis], radiusDeg);
        PatternSet amb = paper(joint, 1000, HemisphereMode.AS_SAMPLED, seed).train();
        PatternSet nonAmb = paper(joint, 1000, HemisphereMode.CANONICAL, seed).train();
        assertThat(Fixtures.negativeW(amb)).isZero();
        assertThat(Pca.of(amb).eigenvalues()).containsExactly(Pca.of(nonAmb).eigenvalues());
        assertThat(Pca.of(amb).eigenvectors()).isDeepEqualTo(Pca.of(nonAmb).eigenvectors());
    }

    /**
     * (d): above 90 degrees a share {@code (2r - 180) / 2r} of the swings pass 180 degrees and have {@code w < 0}
     * (at least 10 per cent from 100 degrees), and mapping them to {@code w >= 0} changes the centred PCA; the
     * uncentred one cannot see the mapping ({@code q q^T = (-q)(-q)^T}).
     */
    @Property(tries = 25)
    void otherSideAboveNinetyDegrees(@ForAll @DoubleRange(min = 100, max = 175) double radiusDeg,
                                     @ForAll @LongRange(min = 1) long seed) {
        Joint joint = Fixtures.cone(Vec3.Z, radiusDeg);
        PatternSet amb = paper(joint, 1000, HemisphereMode.AS_SAMPLED, seed).train();
        PatternSet nonAmb = paper(joint, 1000, HemisphereMode.CANONICAL, seed).train();
        double share = (2 * radiusDeg - 180) / (2 * radiusDeg);
        double sd = Math.sqrt(share * (1 - share) / 1000);
        assertThat(Fixtures.negativeW(amb) / 1000.0).isCloseTo(share, within(5 * sd));
        assertThat(Fixtures.negativeW(nonAmb)).isZero();
        assertThat(Pca.of(amb).mean()[0]).isLessThan(Pca.of(nonAmb).mean()[0]);
        assertThat(Pca.of(amb, PcaConvention.UNCENTRED).eigenvalues())
                .containsExactly(Pca.of(nonAmb, PcaConvention.UNCENTRED).eigenvalues(), within(1e-12));
    }

    /**
     * Up to 120 degrees half of the swing angles are within the radius and none passes {@code 360 - r}: the
     * simulation balances itself.
     */
    @Property(tries = 20)
    void halfValidUpTo120Degrees(@ForAll @DoubleRange(min = 5, max = 120) double radiusDeg,
                                    @ForAll @LongRange(min = 1) long seed) {
        PatternSet set = paper(Fixtures.cone(Vec3.Y, radiusDeg), 1000, HemisphereMode.AS_SAMPLED, seed).train();
        int valid = 0;
        for (int i = 0; i < set.size(); i++) {
            valid += set.valid(i) ? 1 : 0;
        }
        assertThat(valid / 1000.0).isCloseTo(0.5, within(5 * Math.sqrt(0.25 / 1000)));
    }

    /** A swing by more than a half turn is the rotation of the shorter swing the other way, on the other side. */
    @Property(tries = 50)
    void swingsPastAHalfTurnAreTheOtherSide(@ForAll @LongRange(min = 1) long seed) {
        double[] q = new double[4];
        SamplerSpec.Paper.sample(org.evojoint.random.Rng.seeded(seed), Vec3.X, 2 * Math.PI, q);
        Quaternion p = new Quaternion(q[0], q[1], q[2], q[3]);
        double swingDeg = Math.toDegrees(2 * Math.acos(Math.max(-1, Math.min(1, q[0]))));
        Vec3 end = p.rotate(Vec3.X);
        assertThat(end.angleTo(Vec3.X)).isCloseTo(Math.toRadians(swingDeg <= 180 ? swingDeg : 360 - swingDeg),
                within(1e-9));
        assertThat(q[0] < 0).isEqualTo(swingDeg > 180);
        assertThat(p.norm()).isCloseTo(1, within(1e-12));
    }
}
