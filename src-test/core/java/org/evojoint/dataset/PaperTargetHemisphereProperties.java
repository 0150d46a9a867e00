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
 * Fact (e) of issue 8, the fix: "the valid quaternion and the boundary to which invalid quaternion were corrected
 * were forced to inhabit the same side of the quaternion hyper-sphere" (section 3.2), as
 * {@code dataset.targetHemisphere: canonical}, on the paper sampler's ambiguous datasets (above 90 degrees, as
 * sampled: inputs on both sides). The measurements are in docs/paper-datasets.md.
 */
class PaperTargetHemisphereProperties {

    /** The target kinds that are quaternions, and so have a hemisphere ({@code endpoint} is a direction). */
    private static final java.util.List<TargetKind> QUATERNION_TARGETS = java.util.List.of(TargetKind.CORRECTION,
            TargetKind.CORRECTED);

    private static PatternSet paper(double radiusDeg, TargetKind kind, TargetHemisphere sheet, long seed) {
        return DatasetGenerator.generate(Fixtures.cone(Vec3.Y, radiusDeg), DatasetSpec.builder()
                .sampler(new SamplerSpec.Paper(2)).splits(400, 0, 0).target(kind).targetHemisphere(sheet).seed(seed)
                .build()).train();
    }

    /** The orientation a pattern's target stands for: {@code t q} for {@code correction}, {@code t} itself else. */
    private static Quaternion corrected(PatternSet set, int i, TargetKind kind) {
        return kind == TargetKind.CORRECTION ? set.target(i).multiply(set.input(i)) : set.target(i);
    }

    /**
     * The nearest valid orientation to {@code q} worked out on the cone, independently of the generator: turn the
     * endpoint {@code u} towards the centre {@code c} in their plane, to the angle {@code r} from it.
     */
    private static Quaternion rimCorrected(Quaternion q, Vec3 c, double r) {
        Vec3 u = q.rotate(c);
        Vec3 side = u.minus(c.times(u.dot(c))).normalize();
        Vec3 b = c.times(Math.cos(r)).plus(side.times(Math.sin(r)));
        return Quaternion.fromAxisAngle(u.cross(b).normalize(), u.angleTo(b)).multiply(q);
    }

    private static void assertComponents(Quaternion actual, Quaternion expected, double eps) {
        assertThat(actual.toArray()).containsExactly(expected.toArray(), within(eps));
    }

    /** Every target of the canonical sheet stands for an orientation with {@code w >= 0}; the inputs do not. */
    @Property(tries = 20)
    void canonicalTargetsHaveNonNegativeW(@ForAll @DoubleRange(min = 95, max = 170) double radiusDeg,
                                          @ForAll @LongRange(min = 1) long seed) {
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            PatternSet set = paper(radiusDeg, kind, TargetHemisphere.CANONICAL, seed);
            int otherSide = 0;
            for (int i = 0; i < set.size(); i++) {
                assertThat(corrected(set, i, kind).w()).isGreaterThanOrEqualTo(0);
                otherSide += set.input(i).w() < 0 ? 1 : 0;
                if (set.valid(i) && set.input(i).w() < 0) {
                    // a valid input on the other side: the identity's other quaternion, or the input's
                    Quaternion expected = kind == TargetKind.CORRECTION ? Quaternion.IDENTITY.negate()
                            : set.input(i).negate();
                    assertThat(set.target(i).toArray()).containsExactly(expected.toArray(), within(0.0));
                }
            }
            assertThat(otherSide).isPositive();
            assertThat(set.inferTargetHemisphere(kind)).isEqualTo(TargetHemisphere.CANONICAL);
            assertThat(set.inferTarget()).isEqualTo(kind);
        }
    }

    /**
     * Applying the target gives the rotation today's target gives, and the exact correction worked out on the
     * cone; on the canonical sheet it is that correction's quaternion with {@code w >= 0}, on the input's sheet the
     * one on the input's side. The inputs and their validity are the same.
     */
    @Property(tries = 20)
    void theCanonicalTargetIsTodaysRotation(@ForAll @DoubleRange(min = 95, max = 170) double radiusDeg,
                                            @ForAll @LongRange(min = 1) long seed) {
        double r = Math.toRadians(radiusDeg);
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            PatternSet input = paper(radiusDeg, kind, TargetHemisphere.INPUT, seed);
            PatternSet canonical = paper(radiusDeg, kind, TargetHemisphere.CANONICAL, seed);
            assertThat(canonical.inputs()).isDeepEqualTo(input.inputs());
            for (int i = 0; i < input.size(); i++) {
                assertThat(canonical.valid(i)).isEqualTo(input.valid(i));
                Quaternion q = input.input(i), today = corrected(input, i, kind), fixed = corrected(canonical, i, kind);
                assertThat(Quaternion.geodesicAngle(today, fixed)).isLessThan(1e-7);
                Quaternion exact = input.valid(i) ? q : rimCorrected(q, Vec3.Y, r);
                assertThat(Quaternion.geodesicAngle(fixed, exact)).isLessThan(1e-7);
                Quaternion exactCanonical = exact.w() < 0 ? exact.negate() : exact;
                assertComponents(fixed, exactCanonical, 1e-9);
                assertComponents(today, exact.dot(q) < 0 ? exact.negate() : exact, 1e-9);
                // the two sheets differ by a sign only, exactly
                double sign = canonical.target(i).w() * input.target(i).w() < 0 ? -1 : 1;
                assertThat(canonical.target(i).toArray()).containsExactly(input.target(i).times(sign).toArray(),
                        within(0.0));
            }
        }
    }

    /**
     * One rotation near another on the other side of {@code w = 0}, as the ambiguous datasets hold them (an
     * invalid swing by {@code theta < 180} degrees, and one by nearly {@code 360 - theta} the other way, whose
     * quaternion is nearly the negation): the canonical sheet corrects both to neighbouring quaternions, the
     * input's sheet to nearly opposite ones, for the {@code corrected} target. For {@code correction} it is the
     * other way round: today's {@code k} is one for both, the canonical {@code +-k} opposite, because the
     * canonical correction is what turns each input onto the one sheet.
     */
    @Property(tries = 50)
    void neighbouringRotationsFromBothSidesGetNeighbouringTargetsOnTheCanonicalSheet(
            @ForAll @DoubleRange(min = 95, max = 170) double radiusDeg,
            @ForAll @DoubleRange(min = 0, max = 1) double where, @ForAll @DoubleRange(min = 0, max = 6.28) double phi) {
        Joint joint = Fixtures.cone(Vec3.Y, radiusDeg);
        double r = Math.toRadians(radiusDeg), d = 1e-4;
        // an invalid swing by theta in (r, pi), clear of the rim and of the centre's antipode
        double theta = r + 0.01 + where * (Math.PI - r - 0.02);
        Vec3 n = new Vec3(Math.cos(phi), 0, Math.sin(phi)), n2 = new Vec3(Math.cos(phi + d), 0, Math.sin(phi + d));
        Quaternion q1 = Quaternion.fromAxisAngle(n, theta);
        Quaternion q2 = Quaternion.fromAxisAngle(n2.times(-1), 2 * Math.PI - theta - d); // -(swing by theta + d)
        assertThat(q1.w()).isPositive();
        assertThat(q2.w()).isNegative();
        assertThat(Quaternion.geodesicAngle(q1, q2)).isLessThan(3 * d);
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            Quaternion in1 = target(joint, q1, kind, TargetHemisphere.INPUT);
            Quaternion in2 = target(joint, q2, kind, TargetHemisphere.INPUT);
            Quaternion can1 = target(joint, q1, kind, TargetHemisphere.CANONICAL);
            Quaternion can2 = target(joint, q2, kind, TargetHemisphere.CANONICAL);
            Quaternion near = kind == TargetKind.CORRECTED ? can1 : in1, nearOther = kind == TargetKind.CORRECTED
                    ? can2 : in2;
            Quaternion far = kind == TargetKind.CORRECTED ? in1 : can1, farOther = kind == TargetKind.CORRECTED
                    ? in2 : can2;
            assertThat(near.minus(nearOther).norm()).as(kind.label()).isLessThan(3 * d);
            assertThat(far.plus(farOther).norm()).as(kind.label()).isLessThan(3 * d); // opposite
            assertThat(far.minus(farOther).norm()).as(kind.label()).isGreaterThan(2 - 3 * d);
        }
    }

    /**
     * What the canonical sheet does not smooth: two neighbouring inputs in 4-D on either side of {@code w = 0}
     * are swings by {@code 180 -+ e} degrees about one axis, whose endpoints lie either side of the antipode of the
     * cone's centre, where the nearest rim point jumps across the cone. Their targets jump on both sheets: by
     * {@code 2 cos(r/2)} on the input's (in {@code w} for {@code corrected}) and by {@code 2 sin(r/2)} on the
     * canonical one (in the vector part), the larger above 90 degrees.
     */
    @Property(tries = 30)
    void neighbouringInputsAcrossWZeroStraddleTheConesCutOnBothSheets(
            @ForAll @DoubleRange(min = 95, max = 170) double radiusDeg,
            @ForAll @DoubleRange(min = 0, max = 6.28) double phi) {
        Joint joint = Fixtures.cone(Vec3.Y, radiusDeg);
        double r = Math.toRadians(radiusDeg), e = 1e-4;
        Vec3 n = new Vec3(Math.cos(phi), 0, Math.sin(phi));
        Quaternion q1 = Quaternion.fromAxisAngle(n, Math.PI - e), q2 = Quaternion.fromAxisAngle(n, Math.PI + e);
        assertThat(q1.minus(q2).norm()).isLessThan(2 * e);
        assertThat(q2.w()).isNegative();
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            double input = target(joint, q1, kind, TargetHemisphere.INPUT)
                    .minus(target(joint, q2, kind, TargetHemisphere.INPUT)).norm();
            double canonical = target(joint, q1, kind, TargetHemisphere.CANONICAL)
                    .minus(target(joint, q2, kind, TargetHemisphere.CANONICAL)).norm();
            assertThat(input).as(kind.label()).isCloseTo(2 * Math.cos(r / 2), within(1e-3));
            assertThat(canonical).as(kind.label()).isCloseTo(2 * Math.sin(r / 2), within(1e-3));
        }
    }

    /** The generator's target of the single input {@code q}, with the generator's own code. */
    private static Quaternion target(Joint joint, Quaternion q, TargetKind kind, TargetHemisphere sheet) {
        double[] in = q.toArray(), k = new double[4], out = new double[4];
        joint.newCorrector().correction(in, 0, k, 0);
        DatasetSpec spec = DatasetSpec.builder().target(kind).targetHemisphere(sheet).build();
        DatasetGenerator.target(spec, joint.limb().restDirection(), in, k, new double[4], out);
        return Quaternion.of(out, 0);
    }
}
