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
 * the key), read with its defaults, written back when set, and bad values refused in one line naming the key.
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

    static Stream<Arguments> bad() {
        return Stream.of(
                Arguments.of(withDeadZone("true"), "training.deadZone", "must be an object"),
                Arguments.of(withDeadZone("{\"width\": 2}"), "training.deadZone.width", "unknown key"),
                Arguments.of(withDeadZone("{\"percentile\": 101}"), "training.deadZone.percentile", "[50, 100]"),
                Arguments.of(withDeadZone("{\"percentile\": 10}"), "training.deadZone.percentile", "got 10"),
                Arguments.of(withDeadZone("{\"ratio\": 1}"), "training.deadZone.ratio", "(1, 100]"),
                Arguments.of(withDeadZone("{\"ratio\": \"2\"}"), "training.deadZone.ratio", "must be a number"));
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
