package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;

import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.EvolutionConfigs;
import org.evojoint.testing.Samples;
import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Builders;
import net.jqwik.api.Combinators;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** {@code read(write(c))} equals {@code c}, for cones, polygons and every dataset, evolution and training option. */
class ConfigRoundTripProperties {

    @Property(tries = 300, seed = "20260101")
    void writtenConfigReadsBackEqual(@ForAll("configs") RunConfig c) {
        String json = ConfigWriter.toJsonString(c);

        RunConfig back = ConfigReader.parse(json);

        assertThat(back).isEqualTo(c);
        assertThat(ConfigWriter.toJsonString(back)).isEqualTo(json);
    }

    @Property(tries = 100, seed = "20260102")
    void buildersRebuildEqualValues(@ForAll("configs") RunConfig c) {
        assertThat(c.toBuilder().build()).isEqualTo(c);
        assertThat(c.evolution().toBuilder().build()).isEqualTo(c.evolution());
        assertThat(c.training().toBuilder().build()).isEqualTo(c.training());
        assertThat(c.dataset().toBuilder().build()).isEqualTo(c.dataset());
        ConstraintConfig k = c.constraint();
        ConstraintConfig rebuilt = k instanceof ConstraintConfig.Cone cone ? cone.toBuilder().build()
                : ((ConstraintConfig.Polygon) k).toBuilder().build();
        assertThat(rebuilt).isEqualTo(k);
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
                "\"target\" : \"endpoint\"", "\"seed\" : 1");
    }

    @Provide
    Arbitrary<RunConfig> configs() {
        Arbitrary<Vec3> axis = directions();
        return Combinators.combine(names(), names(), axis, constraints(), datasets(), evolutionAndTraining())
                .as((name, description, a, constraint, dataset, et) -> new RunConfig(name, description, a,
                        constraint, dataset, (EvolutionConfig) et[0], (TrainingConfig) et[1]));
    }

    @Example
    void writerSpellsOutEvolutionAndTrainingDefaults() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}}");

        String json = ConfigWriter.toJsonString(c);

        assertThat(json).contains("\"maxHidden\" : 30", "\"lamarckian\" : true", "\"elitism\" : 1", "\"generations\" : 50", "\"population\" : 20",
                "\"regularizationWeight\" : 0.01", "\"mutationRate\" : null", "\"algorithm\" : \"irprop+\"",
                "\"initialStep\" : 0.1", "\"stopError\" : 0.001", "\"maxEpochs\" : 500",
                "\"activations\" : [ \"logistic\", \"tanh\", \"identity\" ]");
        assertThat(ConfigReader.parse(json)).isEqualTo(c);
    }

    /** A training section and an evolution section consistent with it (minEpochs <= maxEpochs). */
    private static Arbitrary<Object[]> evolutionAndTraining() {
        return trainings().flatMap(t -> evolutions(t.maxEpochs()).map(e -> new Object[] {e, t}));
    }

    private static Arbitrary<TrainingConfig> trainings() {
        // log-uniform steps with minStep <= initialStep <= maxStep, all within the readable ranges
        Arbitrary<double[]> steps = Combinators.combine(fullDoubles(-11.9, 5.9), fullDoubles(0, 20), fullDoubles(0, 8))
                .as((e, down, up) -> {
                    double init = Math.pow(10, e);
                    return new double[] {init * Math.pow(10, -down), init, Math.min(1e6, init * Math.pow(10, up))};
                });
        return Builders.withBuilder(() -> new Object[9])
                .use(Arbitraries.of(RpropVariant.class)).in((a, v) -> { a[0] = v; return a; })
                .use(fullDoubles(1, 100).filter(x -> x > 1)).in((a, v) -> { a[1] = v; return a; })
                .use(fullDoubles(0, 1).filter(x -> x > 0)).in((a, v) -> { a[2] = v; return a; })
                .use(steps).in((a, v) -> { a[3] = v; return a; })
                .use(Arbitraries.integers().between(1, 10_000_000)).in((a, v) -> { a[4] = v; return a; })
                .use(Arbitraries.oneOf(fullDoubles(0, 10), Arbitraries.of(0.0, 1e300))).in((a, v) -> { a[5] = v; return a; })
                .use(Arbitraries.of(StopMeasure.class)).in((a, v) -> { a[6] = v; return a; })
                .use(Arbitraries.of(WeightInit.class)).in((a, v) -> { a[7] = v; return a; })
                .use(Combinators.combine(fullDoubles(0, 1000), Arbitraries.integers().between(0, 1000))
                        .as((r, h) -> new Object[] {r, h})).in((a, v) -> { a[8] = v; return a; })
                .build(a -> {
                    double[] st = (double[]) a[3];
                    Object[] rh = (Object[]) a[8];
                    return new TrainingConfig(new RpropSettings((RpropVariant) a[0], (double) a[1], (double) a[2],
                            st[1], st[0], st[2]), (int) a[4], (double) a[5], (StopMeasure) a[6], (WeightInit) a[7],
                            (double) rh[0], (int) rh[1]);
                });
    }

    private static Arbitrary<EvolutionConfig> evolutions(int maxEpochs) {
        Arbitrary<Double> unit = Arbitraries.oneOf(fullDoubles(0, 1), Arbitraries.of(0.0, 1.0));
        return Builders.withBuilder(EvolutionConfigs::defaults)
                .use(Arbitraries.integers().between(1, 1_000_000)).in((b, v) -> { b.generations = v; return b; })
                .use(Arbitraries.integers().between(2, 100_000)).in((b, v) -> { b.population = v; return b; })
                .use(Arbitraries.integers().between(0, 1000)).in((b, v) -> { b.maxHidden = v; return b; })
                .use(Arbitraries.of(Connectivity.class)).in((b, v) -> { b.connectivity = v; return b; })
                .use(Arbitraries.doubles().between(0, 1)).in((b, v) -> {
                    b.hiddenLayers = (int) Math.floor(v * Math.max(1, b.maxHidden));
                    return b;
                })
                .use(Arbitraries.of(true, false).list().ofSize(7)).in((b, v) -> {
                    b.evolveLinks = v.get(0);
                    b.evolveHidden = v.get(1);
                    b.evolveEpochs = v.get(2);
                    b.evolveInitialStep = v.get(3);
                    b.evolveActivations = v.get(4);
                    b.evolveTemplates = v.get(5);
                    b.lamarckian = v.get(6);
                    return b;
                })
                .use(Arbitraries.of(Activation.class).list().uniqueElements().ofMinSize(1).ofMaxSize(3))
                .in((b, v) -> { b.activations = v; return b; })
                .use(Arbitraries.of(Activation.class).list().ofSize(2)).in((b, v) -> {
                    b.hiddenActivation = v.get(0);
                    b.outputActivation = v.get(1);
                    return b;
                })
                .use(unit.list().ofSize(4)).in((b, v) -> {
                    b.regularizationWeight = v.get(0);
                    b.crossoverRate = v.get(1);
                    b.initialDensity = v.get(2);
                    b.winProbability = v.get(3) == 0 ? 1 : v.get(3);
                    return b;
                })
                .use(Arbitraries.oneOf(Arbitraries.just(OptionalDouble.empty()), unit.map(OptionalDouble::of)))
                .in((b, v) -> { b.mutationRate = v; return b; })
                // population is set above: tournament size in [1, population], elitism in [0, population - 1]
                .use(fullDoubles(0, 1).list().ofSize(3)).in((b, v) -> {
                    b.tournamentSize = 1 + (int) (v.get(0) * b.population);
                    b.elitism = (int) (v.get(1) * b.population);
                    b.minEpochs = (int) Math.round(v.get(2) * maxEpochs);
                    return b;
                })
                .use(Arbitraries.integers().between(1, 20)).in((b, v) -> { b.epochBits = v; return b; })
                .use(Arbitraries.longs()).in((b, v) -> { b.seed = v; return b; })
                .build(EvolutionConfigs::build);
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
                Arbitraries.doubles().between(0.01, SamplerSpec.Paper.MAX_SPAN).map(SamplerSpec.Paper::new),
                fullDoubles(-180, 180).list().ofSize(2)
                        .map(l -> new SamplerSpec.SwingTwist(Math.min(l.get(0), l.get(1)), Math.max(l.get(0), l.get(1)))));
        Arbitrary<OptionalDouble> shares = Arbitraries.oneOf(Arbitraries.just(OptionalDouble.empty()),
                fullDoubles(0, 1).map(OptionalDouble::of), Arbitraries.of(0.0, 1.0).map(OptionalDouble::of));
        Arbitrary<BoundaryFocus> focuses = Arbitraries.oneOf(
                Combinators.combine(fullDoubles(0, 1), fullDoubles(0, 90).filter(x -> x > 0)).as(BoundaryFocus::new),
                Arbitraries.of(0.0, 1.0).map(share -> new BoundaryFocus(share, 90))).injectNull(0.4);
        return Builders.withBuilder(() -> new Object[10])
                .use(samplers).in((a, v) -> { a[0] = v; return a; })
                .use(Arbitraries.integers().between(1, DatasetSpec.MAX_SPLIT)).in((a, v) -> { a[1] = v; return a; })
                .use(Arbitraries.integers().between(0, DatasetSpec.MAX_SPLIT)).in((a, v) -> { a[2] = v; return a; })
                .use(Arbitraries.integers().between(0, DatasetSpec.MAX_SPLIT)).in((a, v) -> { a[3] = v; return a; })
                .use(Arbitraries.of(HemisphereMode.class)).in((a, v) -> { a[4] = v; return a; })
                .use(Arbitraries.of(TargetKind.class)).in((a, v) -> { a[5] = v; return a; })
                .use(shares).in((a, v) -> { a[6] = v; return a; })
                .use(Arbitraries.longs()).in((a, v) -> { a[7] = v; return a; })
                .use(Arbitraries.of(TargetHemisphere.class)).in((a, v) -> { a[8] = v; return a; })
                .use(focuses).in((a, v) -> { a[9] = v; return a; })
                // a boundary focus only without an invalid share, an endpoint target only on the input hemisphere:
                // the other combinations are refused
                .build(a -> new DatasetSpec((SamplerSpec) a[0], (int) a[1], (int) a[2], (int) a[3],
                        (HemisphereMode) a[4], (TargetKind) a[5], (OptionalDouble) a[6], (long) a[7],
                        InputMode.SWING, a[5] == TargetKind.ENDPOINT ? TargetHemisphere.INPUT : (TargetHemisphere) a[8],
                        ((OptionalDouble) a[6]).isPresent() ? Optional.empty()
                                : Optional.ofNullable((BoundaryFocus) a[9])));
    }
}
