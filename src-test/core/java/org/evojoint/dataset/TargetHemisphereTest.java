package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import java.util.OptionalDouble;

import org.evojoint.config.ConfigReader;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * {@code dataset.targetHemisphere} for every sampler, hemisphere mode and input mode: the canonical sheet changes
 * targets by a sign only, as its definition says, and the default changes nothing.
 */
class TargetHemisphereTest {

    /** The target kinds that are quaternions, and so have a hemisphere ({@code endpoint} is a direction). */
    private static final java.util.List<TargetKind> QUATERNION_TARGETS = java.util.List.of(TargetKind.CORRECTION,
            TargetKind.CORRECTED);

    /** A concave-free square polygon about Y: its corrections of pure swings have twist, unlike the cone's. */
    private static final Joint SQUARE = new Joint(Limb.along(Vec3.Y), PolygonConstraint.of(Vec3.Y, List.of(
            new Vec3(0.5, 1, 0.5), new Vec3(-0.5, 1, 0.5), new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5))));

    private static final List<SamplerSpec> SAMPLERS = List.of(new SamplerSpec.Swing(),
            new SamplerSpec.SwingTwist(-180, 180), new SamplerSpec.Uniform(), new SamplerSpec.Paper(2));

    private static DatasetSpec spec(SamplerSpec sampler, HemisphereMode mode, TargetKind kind, TargetHemisphere h) {
        return new DatasetSpec(sampler, 600, 0, 0, mode, kind, OptionalDouble.empty(), 5, InputMode.QUATERNION, h);
    }

    @Test
    void theSignRuleIsQuaternionCanonicalsWithItsTieBreak() {
        double[][] cases = {{0.5, -1, 0, 0}, {-0.5, 1, 0, 0}, {0, -0.6, 0.8, 0}, {0, 0, 0, -1}, {0, 0, 0.3, -1},
            {-0.0, 0.0, 1, 0}};
        for (double[] c : cases) {
            Quaternion q = Quaternion.of(c, 0);
            double expected = q.canonical().equals(q) ? 1 : -1;
            assertThat(TargetHemisphere.CANONICAL.sign(c, 0)).as(q.toString()).isEqualTo(expected);
            assertThat(TargetHemisphere.INPUT.sign(c, 0)).isEqualTo(1);
        }
        assertThat(TargetHemisphere.labels()).containsExactly("input", "canonical");
        assertThat(TargetHemisphere.fromLabel("canonical")).isEqualTo(TargetHemisphere.CANONICAL);
    }

    /**
     * Every sampler (twists included, whose corrected orientations can be half turns) and every hemisphere mode
     * ({@code both} included: the canonical corrected target does not follow the input's random sign, the
     * canonical correction does): the same inputs, and the canonical target is the input-sheet one times the sign
     * that makes the corrected orientation canonical, exactly.
     */
    @ParameterizedTest
    @EnumSource(HemisphereMode.class)
    void theCanonicalTargetIsTheInputOneTimesTheCanonicalSign(HemisphereMode mode) {
        for (SamplerSpec sampler : SAMPLERS) {
            for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
                PatternSet in = DatasetGenerator.generate(SQUARE, spec(sampler, mode, kind, TargetHemisphere.INPUT))
                        .train();
                PatternSet can = DatasetGenerator.generate(SQUARE,
                        spec(sampler, mode, kind, TargetHemisphere.CANONICAL)).train();
                assertThat(can.inputs()).isDeepEqualTo(in.inputs());
                int flipped = 0;
                for (int i = 0; i < in.size(); i++) {
                    Quaternion q = in.input(i), t = in.target(i);
                    Quaternion corrected = kind == TargetKind.CORRECTION ? (in.valid(i) ? q : t.multiply(q)) : t;
                    boolean canonical = corrected.canonical().equals(corrected);
                    Quaternion expected = canonical ? t : t.times(-1);
                    assertThat(can.target(i)).as("%s %s %s pattern %d", sampler.label(), mode.label(), kind.label(), i)
                            .isEqualTo(expected);
                    flipped += canonical ? 0 : 1;
                }
                if (!(sampler instanceof SamplerSpec.Swing) && !(sampler instanceof SamplerSpec.Paper)
                        || mode == HemisphereMode.BOTH) {
                    assertThat(flipped).as("%s %s %s", sampler.label(), mode.label(), kind.label()).isPositive();
                }
            }
        }
    }

    /**
     * The input mode {@code swing}: a swing's target is the canonical sheet's for the swing itself, so the
     * network's targets are a function of what it is fed, and the rotation is the input sheet's.
     */
    @Test
    void swingModeTargetsAreTheCanonicalSheetsOfTheSwings() {
        Vec3 a = Vec3.Y;
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            PatternSet set = DatasetGenerator.generate(SQUARE, spec(new SamplerSpec.Uniform(),
                    HemisphereMode.AS_SAMPLED, kind, TargetHemisphere.CANONICAL)).train();
            PatternSet fed = InputMode.SWING.trainingSet(set, kind, TargetHemisphere.CANONICAL, a);
            PatternSet today = InputMode.SWING.trainingSet(set, kind, TargetHemisphere.INPUT, a);
            assertThat(InputMode.QUATERNION.trainingSet(set, kind, TargetHemisphere.CANONICAL, a)).isSameAs(set);
            for (int i = 0; i < set.size(); i++) {
                Quaternion s = fed.input(i);
                assertThat(s).isEqualTo(today.input(i));
                var exact = SQUARE.correct(s);
                Quaternion c = exact.corrected().canonical();
                Quaternion expected = kind == TargetKind.CORRECTION ? c.multiply(s.conjugate()) : c;
                assertThat(fed.target(i).equals(expected, 1e-12)).as("pattern %d, %s: %s vs %s", i, kind,
                        fed.target(i), expected).isTrue();
                assertThat(fed.valid(i)).isEqualTo(set.valid(i));
            }
        }
    }

    /**
     * Fed the swings, a network sees only {@code w >= 0}, and on a cone about the limb the swings' corrected
     * orientations have {@code w > 0}: the paper sampler's ambiguous datasets give the same training patterns on
     * both sheets (docs/paper-datasets.md, fact (e)).
     */
    @Test
    void inSwingModeThePaperSamplersSheetsTrainAlike() {
        Joint cone = Fixtures.cone(Vec3.Y, 150);
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            PatternSet in = DatasetGenerator.generate(cone, spec(new SamplerSpec.Paper(2), HemisphereMode.AS_SAMPLED,
                    kind, TargetHemisphere.INPUT)).train();
            PatternSet can = DatasetGenerator.generate(cone, spec(new SamplerSpec.Paper(2), HemisphereMode.AS_SAMPLED,
                    kind, TargetHemisphere.CANONICAL)).train();
            assertThat(can).isNotEqualTo(in);
            PatternSet fedIn = InputMode.SWING.trainingSet(in, kind, TargetHemisphere.INPUT, Vec3.Y);
            PatternSet fedCan = InputMode.SWING.trainingSet(can, kind, TargetHemisphere.CANONICAL, Vec3.Y);
            assertThat(fedCan.inputs()).isDeepEqualTo(fedIn.inputs());
            for (int i = 0; i < in.size(); i++) {
                assertThat(fedCan.target(i).toArray()).containsExactly(fedIn.target(i).toArray(),
                        org.assertj.core.api.Assertions.within(1e-15));
            }
        }
    }

    /** Targets that stand for orientations with {@code w > 0} on inputs with {@code w > 0} are one on both sheets. */
    @Test
    void whereBothSheetsAgreeTheDatasetsAreEqual() {
        for (TargetKind kind : QUATERNION_TARGETS) { // the kinds a hemisphere applies to
            Dataset in = DatasetGenerator.generate(Fixtures.CONE_20,
                    spec(new SamplerSpec.Swing(), HemisphereMode.AS_SAMPLED, kind, TargetHemisphere.INPUT));
            Dataset can = DatasetGenerator.generate(Fixtures.CONE_20,
                    spec(new SamplerSpec.Swing(), HemisphereMode.AS_SAMPLED, kind, TargetHemisphere.CANONICAL));
            assertThat(can).isEqualTo(in);
            assertThat(in.train().inferTargetHemisphere(kind)).isNull(); // it fits both
        }
    }

    /**
     * The default is today's construction: the specification without the key is {@code input}, and the bundled
     * paper-datasets sample generates the file it generated before the key existed (its SHA-256 then).
     */
    @Test
    void theDefaultLeavesDatasetsUnchanged() throws Exception {
        var config = ConfigReader.read(Samples.dir().resolve("datasets/paper-cone-120.json"));
        assertThat(config.dataset().targetHemisphere()).isEqualTo(TargetHemisphere.INPUT);
        assertThat(DatasetSpec.DEFAULT.targetHemisphere()).isEqualTo(TargetHemisphere.INPUT);
        Dataset d = DatasetGenerator.generate(config.joint(), config.dataset());
        StringWriter w = new StringWriter();
        DatasetCsv.write(d, w);
        byte[] sha = MessageDigest.getInstance("SHA-256").digest(w.toString().getBytes(StandardCharsets.UTF_8));
        assertThat(HexFormat.of().formatHex(sha))
                .isEqualTo("061cef1ce1bb36d16555fc0ce50d927debd800cfed6ec0e1c802dfbd2142c3e0");
        assertThat(d.all().inferTargetHemisphere(TargetKind.CORRECTION)).isEqualTo(TargetHemisphere.INPUT);
    }
}
