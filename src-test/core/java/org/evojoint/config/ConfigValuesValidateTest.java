package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.util.List;
import java.util.function.Supplier;
import java.util.stream.Stream;

import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.io.InvalidValueException;
import org.evojoint.network.Activation;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** A value built in code is checked exactly as one read from JSON: the same rule, the same message. */
class ConfigValuesValidateTest {

    private static final String CONE = "\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}";
    private static final RunConfig BASE = ConfigReader.parse("{" + CONE + "}");

    private static Arguments evo(String json, Supplier<?> code) {
        return Arguments.of("{" + CONE + ", \"evolution\": {" + json + "}}", code);
    }

    private static Arguments train(String json, Supplier<?> code) {
        return Arguments.of("{" + CONE + ", \"training\": {" + json + "}}", code);
    }

    private static Arguments data(String json, Supplier<?> code) {
        return Arguments.of("{" + CONE + ", \"dataset\": {" + json + "}}", code);
    }

    static Stream<Arguments> sameRuleTwice() {
        EvolutionConfig e = EvolutionConfig.DEFAULT;
        TrainingConfig t = TrainingConfig.DEFAULT;
        DatasetSpec d = DatasetSpec.DEFAULT;
        return Stream.of(
                evo("\"population\": 1", () -> e.toBuilder().population(1).build()),
                evo("\"generations\": 0", () -> e.toBuilder().generations(0).build()),
                evo("\"population\": 6, \"elitism\": 6", () -> e.toBuilder().population(6).elitism(6).build()),
                evo("\"population\": 4, \"tournamentSize\": 5",
                        () -> e.toBuilder().population(4).tournamentSize(5).build()),
                evo("\"winProbability\": 0", () -> e.toBuilder().winProbability(0).build()),
                evo("\"winProbability\": 1.01", () -> e.toBuilder().winProbability(1.01).build()),
                evo("\"mutationRate\": 2", () -> e.toBuilder().mutationRate(2).build()),
                evo("\"maxHidden\": 5, \"hiddenLayers\": 6", () -> e.toBuilder().maxHidden(5).hiddenLayers(6).build()),
                evo("\"epochBits\": 21", () -> e.toBuilder().epochBits(21).build()),
                evo("\"initialDensity\": -0.1", () -> e.toBuilder().initialDensity(-0.1).build()),
                evo("\"activations\": [\"tanh\", \"identity\", \"tanh\"]",
                        () -> e.toBuilder().activations(Activation.TANH, Activation.IDENTITY, Activation.TANH).build()),
                evo("\"activations\": []", () -> e.toBuilder().activations(List.of()).build()),
                Arguments.of("{" + CONE + ", \"evolution\": {\"minEpochs\": 101}, \"training\": {\"maxEpochs\": 100}}",
                        (Supplier<?>) () -> BASE.toBuilder().training(b -> b.maxEpochs(100))
                                .evolution(b -> b.minEpochs(101)).build()),
                train("\"etaPlus\": 1", () -> t.toBuilder().etaPlus(1).build()),
                train("\"etaMinus\": 0", () -> t.toBuilder().etaMinus(0).build()),
                train("\"minStep\": 0.2", () -> t.toBuilder().minStep(0.2).build()),
                train("\"initialStep\": 60", () -> t.toBuilder().initialStep(60).build()),
                train("\"initialStep\": 0", () -> t.toBuilder().initialStep(0).build()),
                train("\"maxEpochs\": 0", () -> t.toBuilder().maxEpochs(0).build()),
                train("\"stopError\": -1", () -> t.toBuilder().stopError(-1).build()),
                train("\"initRange\": -1", () -> t.toBuilder().initRange(-1).build()),
                data("\"train\": 0", () -> d.toBuilder().train(0).build()),
                data("\"validation\": 10000001", () -> d.toBuilder().validation(10_000_001).build()),
                data("\"invalidShare\": 1.5", () -> d.toBuilder().invalidShare(1.5).build()),
                data("\"sampler\": \"swing-twist\", \"twistRangeDeg\": [30, -30]",
                        () -> new SamplerSpec.SwingTwist(30, -30)),
                Arguments.of("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 180}}",
                        (Supplier<?>) () -> new ConstraintConfig.Cone(Vec3.Y, 180)),
                Arguments.of("{\"constraint\": {\"type\": \"polygon\", \"center\": \"Y\", \"vertices\": [\"X\", \"Z\"]}}",
                        (Supplier<?>) () -> new ConstraintConfig.Polygon(Vec3.Y, List.of(Vec3.X, Vec3.Z))),
                Arguments.of("{\"constraint\": {\"type\": \"polygon\", \"center\": \"Y\","
                        + " \"vertices\": [[1, 0, 0], [-1, 0, 0], [0, 0, 1]]}}",
                        (Supplier<?>) () -> new ConstraintConfig.Polygon(Vec3.Y,
                                List.of(Vec3.X, Vec3.X.negate(), Vec3.Z))));
    }

    @ParameterizedTest(name = "[{index}] {0}")
    @MethodSource("sameRuleTwice")
    void builtInCodeFailsAsReadFromJson(String json, Supplier<?> code) {
        ConfigException read = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(json));
        InvalidValueException built = catchThrowableOfType(InvalidValueException.class, code::get);

        assertThat(read).as("reading %s", json).isNotNull();
        assertThat(built).as("building the value of %s", json).isNotNull();
        assertThat(built.key()).isEqualTo(read.key());
        assertThat(built.getMessage()).isEqualTo(read.getMessage()).doesNotContain("\n");
    }

    @Test
    void buildersChangeOneKey() {
        EvolutionConfig e = EvolutionConfig.DEFAULT.toBuilder().population(30).build();
        assertThat(e.population()).isEqualTo(30);
        assertThat(e.toBuilder().population(20).build()).isEqualTo(EvolutionConfig.DEFAULT);

        TrainingConfig t = TrainingConfig.DEFAULT.toBuilder().etaMinus(0.25).build();
        assertThat(t.rprop().etaMinus()).isEqualTo(0.25);
        assertThat(t.toBuilder().etaMinus(0.5).build()).isEqualTo(TrainingConfig.DEFAULT);

        DatasetSpec d = DatasetSpec.DEFAULT.toBuilder().seed(9).build();
        assertThat(d.seed()).isEqualTo(9);
        assertThat(d.toBuilder().seed(1).build()).isEqualTo(DatasetSpec.DEFAULT);

        RunConfig r = BASE.toBuilder().name("shoulder").evolution(b -> b.seed(7)).build();
        assertThat(r.name()).isEqualTo("shoulder");
        assertThat(r.evolution().seed()).isEqualTo(7);
        assertThat(r.toBuilder().name("").evolution(b -> b.seed(1)).build()).isEqualTo(BASE);

        ConstraintConfig.Cone c = ((ConstraintConfig.Cone) BASE.constraint()).toBuilder().radiusDeg(35).build();
        assertThat(c).isEqualTo(new ConstraintConfig.Cone(Vec3.Y, 35));
    }

    @Test
    void aBuilderChecksOnlyWhenBuilt() {
        // a form changes population before tournament size: the intermediate state is never checked
        EvolutionConfig e = EvolutionConfig.DEFAULT.toBuilder().tournamentSize(8).population(8).build();

        assertThat(e.tournamentSize()).isEqualTo(8);
    }

    @Test
    void absentOptionalsAreEmptyNotNaN() {
        assertThat(EvolutionConfig.DEFAULT.mutationRate()).isEmpty();
        assertThat(EvolutionConfig.DEFAULT.toBuilder().mutationRate(0.5).defaultMutationRate().build())
                .isEqualTo(EvolutionConfig.DEFAULT);
        InvalidValueException nan = catchThrowableOfType(InvalidValueException.class,
                () -> EvolutionConfig.DEFAULT.toBuilder().mutationRate(Double.NaN).build());
        assertThat(nan.getMessage()).isEqualTo("evolution.mutationRate: must be in [0, 1], got NaN");
    }

    @Test
    void allowedLabelsComeFromTheEnums() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{" + CONE + ", \"evolution\": {\"connectivity\": \"full\"}}"));

        assertThat(e.getMessage()).isEqualTo("evolution.connectivity: must be one of "
                + String.join(", ", Connectivity.labels()) + ", got \"full\"");
    }

    @Test
    void seedBelowTheRangeIsTooSmall() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{" + CONE + ", \"dataset\": {\"seed\": -99999999999999999999}}"));

        assertThat(e.key()).isEqualTo("dataset.seed");
        assertThat(e.getMessage()).contains("is too small", "[-9223372036854775808, 9223372036854775807]")
                .doesNotContain("too large");
    }

    @Test
    void seedAboveTheRangeIsTooLarge() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{" + CONE + ", \"evolution\": {\"seed\": 9223372036854775808}}"));

        assertThat(e.getMessage()).contains("is too large", "9223372036854775807").doesNotContain("too small");
    }

    @Test
    void countBeyondThe32BitRangeIsNamed() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{" + CONE + ", \"evolution\": {\"population\": -3000000000}}"));

        assertThat(e.getMessage()).isEqualTo("evolution.population: is too small, got -3000000000");
    }
}
