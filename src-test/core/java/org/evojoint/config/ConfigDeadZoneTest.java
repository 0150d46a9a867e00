package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.io.Json;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * {@code training.deadZone}: absent by default and then not written (configurations stay byte for byte as before
 * the key), read with its defaults (a {@code deadZone} without {@code validPatterns} means 2000), written back when
 * set with all three keys, and bad values refused in one line naming the key.
 */
class ConfigDeadZoneTest {

    private static final String CONE = "\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}";

    private static String withDeadZone(String zone) {
        return "{" + CONE + ", \"training\": {\"deadZone\": " + zone + "}}";
    }

    @Test
    void absentMeansNoneAndIsNotWritten() {
        RunConfig c = ConfigReader.parse("{" + CONE + "}");
        assertThat(c.training().deadZone()).isEmpty();
        assertThat(ConfigWriter.toJsonString(c)).doesNotContain("deadZone");
        assertThat(TrainingConfig.DEFAULT.deadZone()).isEmpty();
    }

    @Test
    void anEmptyObjectTakesTheDefaultsAndASetZoneRoundTrips() throws Exception {
        RunConfig c = ConfigReader.parse(withDeadZone("{}"));
        assertThat(c.training().deadZone()).contains(DeadZoneSpec.DEFAULT);
        assertThat(DeadZoneSpec.DEFAULT).isEqualTo(new DeadZoneSpec(99.5, 2));

        RunConfig set = ConfigReader.parse(withDeadZone("{\"percentile\": 99, \"ratio\": 3}"));
        JsonNode written = Json.parse(ConfigWriter.toJsonString(set));
        assertThat(written.get("training").get("deadZone").get("percentile").asDouble()).isEqualTo(99);
        assertThat(written.get("training").get("deadZone").get("ratio").asDouble()).isEqualTo(3);
        assertThat(ConfigReader.parse(ConfigWriter.toJsonString(set))).isEqualTo(set);
        assertThat(set.toBuilder().training(t -> t.maxEpochs(7)).build().training().deadZone())
                .contains(new DeadZoneSpec(99, 3));
    }

    @Test
    void validPatternsIsReadAndWrittenInsideDeadZoneAndAbsentMeans2000() throws Exception {
        RunConfig absent = ConfigReader.parse(withDeadZone("{\"percentile\": 99}"));
        assertThat(absent.training().deadZone().orElseThrow().validPatterns()).isEqualTo(2000);
        assertThat(DeadZoneSpec.DEFAULT.validPatterns()).isEqualTo(2000);
        JsonNode written = Json.parse(ConfigWriter.toJsonString(absent)).get("training").get("deadZone");
        assertThat(written.get("validPatterns").asInt()).isEqualTo(2000);
        assertThat(written.get("validPatterns").isInt()).isTrue();

        for (int n : new int[] {0, 1, 500, 1_000_000}) {
            RunConfig c = ConfigReader.parse(withDeadZone("{\"validPatterns\": " + n + "}"));
            assertThat(c.training().deadZone()).contains(new DeadZoneSpec(99.5, 2, n));
            assertThat(c.training().deadZone().orElseThrow().drawsSample()).isEqualTo(n > 0);
            String json = ConfigWriter.toJsonString(c);
            assertThat(Json.parse(json).get("training").get("deadZone").get("validPatterns").asInt()).isEqualTo(n);
            assertThat(ConfigReader.parse(json)).isEqualTo(c);
        }
        // the key stays inside deadZone: training has no validPatterns of its own
        assertThat(Json.parse(ConfigWriter.toJsonString(absent)).get("training").has("validPatterns")).isFalse();
    }

    static Stream<Arguments> bad() {
        return Stream.of(
                Arguments.of(withDeadZone("true"), "training.deadZone", "must be an object"),
                Arguments.of(withDeadZone("{\"width\": 2}"), "training.deadZone.width", "unknown key"),
                Arguments.of(withDeadZone("{\"percentile\": 101}"), "training.deadZone.percentile", "[50, 100]"),
                Arguments.of(withDeadZone("{\"percentile\": 10}"), "training.deadZone.percentile", "got 10"),
                Arguments.of(withDeadZone("{\"ratio\": 1}"), "training.deadZone.ratio", "(1, 100]"),
                Arguments.of(withDeadZone("{\"ratio\": \"2\"}"), "training.deadZone.ratio", "must be a number"),
                Arguments.of(withDeadZone("{\"validPatterns\": -1}"), "training.deadZone.validPatterns",
                        "must be an integer in [0, 1000000], got -1"),
                Arguments.of(withDeadZone("{\"validPatterns\": 1000001}"), "training.deadZone.validPatterns",
                        "[0, 1000000]"),
                Arguments.of(withDeadZone("{\"validPatterns\": 2.5}"), "training.deadZone.validPatterns",
                        "must be an integer"),
                Arguments.of(withDeadZone("{\"validPatterns\": \"2000\"}"), "training.deadZone.validPatterns",
                        "must be"));
    }

    @ParameterizedTest
    @MethodSource("bad")
    void aBadValueNamesItsKeyInOneLine(String json, String key, String fragment) {
        ConfigException e = catchThrowableOfType(() -> ConfigReader.parse(json), ConfigException.class);
        assertThat(e).isNotNull();
        assertThat(e.key()).isEqualTo(key);
        assertThat(e.getMessage()).startsWith(key + ": ").contains(fragment).doesNotContain("\n");
    }
}
