package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;

import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.Samples;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Builders;
import net.jqwik.api.Combinators;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** {@code read(write(c))} equals {@code c}, for cones, polygons and every dataset option. */
class ConfigRoundTripProperties {

    @Property(tries = 300, seed = "20260101")
    void writtenConfigReadsBackEqual(@ForAll("configs") RunConfig c) {
        String json = ConfigWriter.toJsonString(c);

        RunConfig back = ConfigReader.parse(json);

        assertThat(back).isEqualTo(c);
        assertThat(ConfigWriter.toJsonString(back)).isEqualTo(json);
    }

    @Example
    void samplesSurviveTheRoundTrip() {
        for (String name : List.of(Samples.REGULAR, Samples.IRREGULAR)) {
            RunConfig c = ConfigReader.read(Samples.file(name));

            assertThat(ConfigReader.parse(ConfigWriter.toJsonString(c))).isEqualTo(c);
        }
    }

    @Example
    void writerSpellsOutDefaults() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}}");

        String json = ConfigWriter.toJsonString(c);

        assertThat(json).contains("\"axis\" : \"Y\"", "\"center\" : \"Y\"", "\"sampler\" : \"swing\"",
                "\"train\" : 1000", "\"validation\" : 500", "\"test\" : 1000", "\"hemisphere\" : \"as-sampled\"",
                "\"target\" : \"correction\"", "\"seed\" : 1");
    }

    @Provide
    Arbitrary<RunConfig> configs() {
        Arbitrary<Vec3> axis = directions();
        return Combinators.combine(names(), names(), axis, constraints(), datasets())
                .as((name, description, a, constraint, dataset) -> new RunConfig(name, description, a,
                        constraint, dataset));
    }

    /** Doubles in [lo, hi) with all 53 bits random (jqwik's own doubles have a decimal scale). */
    private static Arbitrary<Double> fullDoubles(double lo, double hi) {
        return Arbitraries.longs().map(l -> Math.min(lo + (hi - lo) * ((l >>> 11) * 0x1p-53), Math.nextDown(hi)));
    }

    private static Arbitrary<String> names() {
        return Arbitraries.strings().withCharRange(' ', '~').withChars("äé€\t\n\"\\").ofMaxLength(20);
    }

    /** Principal axes (written by name) and arbitrary unit vectors (written as arrays). */
    private static Arbitrary<Vec3> directions() {
        Arbitrary<Vec3> any = fullDoubles(-1, 1).list().ofSize(3)
                .filter(l -> Math.sqrt(l.get(0) * l.get(0) + l.get(1) * l.get(1) + l.get(2) * l.get(2)) > 0.1)
                .map(l -> new Vec3(l.get(0), l.get(1), l.get(2)).normalize());
        return Arbitraries.frequencyOf(
                net.jqwik.api.Tuple.of(1, Arbitraries.of(Vec3.X, Vec3.Y, Vec3.Z, Vec3.Y.negate())),
                net.jqwik.api.Tuple.of(3, any));
    }

    private static Arbitrary<ConstraintConfig> constraints() {
        Arbitrary<ConstraintConfig> cones = Combinators.combine(directions(),
                fullDoubles(0.001, 179.999)).as(ConstraintConfig.Cone::new);
        Arbitrary<ConstraintConfig> polygons = Combinators.combine(directions(), Arbitraries.integers().between(3, 12),
                fullDoubles(5, 80), fullDoubles(0, 360))
                .as(ConfigRoundTripProperties::regularPolygon);
        return Arbitraries.oneOf(cones, polygons);
    }

    /** A convex regular polygon of {@code n} vertices at {@code radiusDeg} from {@code centre}: always simple. */
    static ConstraintConfig regularPolygon(Vec3 centre, int n, double radiusDeg, double phaseDeg) {
        Vec3 t = centre.anyPerpendicular();
        Vec3 off = Quaternion.fromAxisAngle(t, Math.toRadians(radiusDeg)).rotate(centre);
        List<Vec3> vs = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double turn = Math.toRadians(phaseDeg + 360.0 * i / n);
            vs.add(Quaternion.fromAxisAngle(centre, turn).rotate(off).normalize());
        }
        return new ConstraintConfig.Polygon(centre, vs);
    }

    private static Arbitrary<DatasetSpec> datasets() {
        Arbitrary<SamplerSpec> samplers = Arbitraries.oneOf(
                Arbitraries.just(new SamplerSpec.Swing()),
                Arbitraries.just(new SamplerSpec.Uniform()),
                fullDoubles(-180, 180).list().ofSize(2)
                        .map(l -> new SamplerSpec.SwingTwist(Math.min(l.get(0), l.get(1)), Math.max(l.get(0), l.get(1)))));
        Arbitrary<OptionalDouble> shares = Arbitraries.oneOf(Arbitraries.just(OptionalDouble.empty()),
                fullDoubles(0, 1).map(OptionalDouble::of), Arbitraries.of(0.0, 1.0).map(OptionalDouble::of));
        return Builders.withBuilder(() -> new Object[8])
                .use(samplers).in((a, v) -> { a[0] = v; return a; })
                .use(Arbitraries.integers().between(1, ConfigReader.MAX_SPLIT)).in((a, v) -> { a[1] = v; return a; })
                .use(Arbitraries.integers().between(0, ConfigReader.MAX_SPLIT)).in((a, v) -> { a[2] = v; return a; })
                .use(Arbitraries.integers().between(0, ConfigReader.MAX_SPLIT)).in((a, v) -> { a[3] = v; return a; })
                .use(Arbitraries.of(HemisphereMode.class)).in((a, v) -> { a[4] = v; return a; })
                .use(Arbitraries.of(TargetKind.class)).in((a, v) -> { a[5] = v; return a; })
                .use(shares).in((a, v) -> { a[6] = v; return a; })
                .use(Arbitraries.longs()).in((a, v) -> { a[7] = v; return a; })
                .build(a -> new DatasetSpec((SamplerSpec) a[0], (int) a[1], (int) a[2], (int) a[3],
                        (HemisphereMode) a[4], (TargetKind) a[5], (OptionalDouble) a[6], (long) a[7]));
    }
}
