package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.util.stream.Stream;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Every unusable value is a {@link ConfigException} whose message starts with the dotted key. */
class ConfigErrorsTest {

    private static final String CONE = "\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}";

    /** A valid configuration with the given dataset members. */
    private static String withDataset(String members) {
        return "{" + CONE + ", \"dataset\": {" + members + "}}";
    }

    /** A configuration with the given constraint members. */
    private static String withConstraint(String members) {
        return "{\"constraint\": {" + members + "}}";
    }

    static Stream<Arguments> badConfigs() {
        return Stream.of(
                // unknown keys, at every level
                Arguments.of("{" + CONE + ", \"datset\": {}}", "datset", "unknown key"),
                Arguments.of(withDataset("\"trian\": 10"), "dataset.trian", "unknown key"),
                Arguments.of("{\"limb\": {\"axis\": \"Y\", \"length\": 2}, " + CONE + "}", "limb.length", "unknown key"),
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": 20, \"radius\": 20"),
                        "constraint.radius", "unknown key"),
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": 20, \"vertices\": []"),
                        "constraint.vertices", "unknown key"),
                // wrong types
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": \"20\""), "constraint.radiusDeg",
                        "must be a number"),
                Arguments.of(withDataset("\"train\": \"1000\""), "dataset.train", "must be an integer"),
                Arguments.of(withDataset("\"seed\": true"), "dataset.seed", "must be an integer"),
                Arguments.of(withDataset("\"invalidShare\": \"half\""), "dataset.invalidShare", "must be a number"),
                Arguments.of("{\"name\": 5, " + CONE + "}", "name", "must be a string"),
                Arguments.of(withDataset("\"hemisphere\": 1"), "dataset.hemisphere", "must be a string"),
                Arguments.of(withConstraint("\"type\": 2, \"radiusDeg\": 20"), "constraint.type", "must be a string"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\", \"vertices\": {\"a\": 1}"),
                        "constraint.vertices", "must be an array"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"twistRangeDeg\": {\"min\": 0}"),
                        "dataset.twistRangeDeg", "array of two numbers"),
                Arguments.of("{\"limb\": 3, " + CONE + "}", "limb", "must be an object"),
                Arguments.of("{\"constraint\": [1, 2]}", "constraint", "must be an object"),
                Arguments.of("{" + CONE + ", \"dataset\": \"default\"}", "dataset", "must be an object"),
                Arguments.of("{\"limb\": {\"axis\": {\"x\": 1}}, " + CONE + "}", "limb.axis", "an object"),
                // out of range
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": 0"), "constraint.radiusDeg", "(0, 180)"),
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": 180"), "constraint.radiusDeg", "(0, 180)"),
                Arguments.of(withConstraint("\"type\": \"cone\", \"radiusDeg\": -5"), "constraint.radiusDeg", "got -5"),
                Arguments.of(withDataset("\"train\": 0"), "dataset.train", "got 0"),
                Arguments.of(withDataset("\"test\": -1"), "dataset.test", "got -1"),
                Arguments.of(withDataset("\"validation\": 10000001"), "dataset.validation", "10000000"),
                Arguments.of(withDataset("\"invalidShare\": 1.5"), "dataset.invalidShare", "got 1.5"),
                Arguments.of(withDataset("\"invalidShare\": -0.1"), "dataset.invalidShare", "got -0.1"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"twistRangeDeg\": [30, -30]"),
                        "dataset.twistRangeDeg", "[30, -30]"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"twistRangeDeg\": [-190, 0]"),
                        "dataset.twistRangeDeg", "-180"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"twistRangeDeg\": [0, 180.5]"),
                        "dataset.twistRangeDeg", "180"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"twistRangeDeg\": [0, 10, 20]"),
                        "dataset.twistRangeDeg", "array of two numbers"),
                Arguments.of(withDataset("\"twistRangeDeg\": [-10, 10]"), "dataset.twistRangeDeg", "swing-twist"),
                Arguments.of(withDataset("\"sampler\": \"paper\", \"swingSpan\": 0"), "dataset.swingSpan", "(0, 8]"),
                Arguments.of(withDataset("\"sampler\": \"paper\", \"swingSpan\": 8.5"), "dataset.swingSpan", "got 8.5"),
                Arguments.of(withDataset("\"sampler\": \"paper\", \"swingSpan\": \"twice\""), "dataset.swingSpan",
                        "must be a number"),
                Arguments.of(withDataset("\"swingSpan\": 2"), "dataset.swingSpan", "paper"),
                Arguments.of(withDataset("\"targetHemisphere\": \"w-positive\""), "dataset.targetHemisphere",
                        "must be one of input, canonical, got \"w-positive\""),
                Arguments.of(withDataset("\"targetHemisphere\": true"), "dataset.targetHemisphere", "must be"),
                Arguments.of(withDataset("\"sampler\": \"swing-twist\", \"swingSpan\": 2"), "dataset.swingSpan", "paper"),
                Arguments.of(withDataset("\"sampler\": \"uniform\", \"twistRangeDeg\": [-10, 10]"),
                        "dataset.twistRangeDeg", "swing-twist"),
                // counts that are not integers
                Arguments.of(withDataset("\"train\": 1000.5"), "dataset.train", "must be an integer, got 1000.5"),
                Arguments.of(withDataset("\"seed\": 0.5"), "dataset.seed", "must be an integer"),
                Arguments.of(withDataset("\"seed\": 99999999999999999999"), "dataset.seed", "too large"),
                // directions
                Arguments.of("{\"limb\": {\"axis\": [0, 0, 0]}, " + CONE + "}", "limb.axis", "non-zero"),
                Arguments.of("{\"limb\": {\"axis\": [1, 0]}, " + CONE + "}", "limb.axis", "[x, y, z]"),
                Arguments.of("{\"limb\": {\"axis\": [1, 0, 0, 0]}, " + CONE + "}", "limb.axis", "[x, y, z]"),
                Arguments.of("{\"limb\": {\"axis\": [1, \"0\", 0]}, " + CONE + "}", "limb.axis", "finite numbers"),
                Arguments.of("{\"limb\": {\"axis\": \"W\"}, " + CONE + "}", "limb.axis", "\"W\""),
                Arguments.of(withConstraint("\"type\": \"cone\", \"center\": [0, 0, 0], \"radiusDeg\": 20"),
                        "constraint.center", "non-zero"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\","
                        + " \"vertices\": [[1, 0, 0], [0, 0, 1, 0], [-1, 0, 0]]"), "constraint.vertices[1]", "[x, y, z]"),
                // missing keys
                Arguments.of("{}", "constraint", "required"),
                Arguments.of("{\"constraint\": null}", "constraint", "required"),
                Arguments.of(withConstraint("\"radiusDeg\": 20"), "constraint.type", "required"),
                Arguments.of(withConstraint("\"type\": \"cone\""), "constraint.radiusDeg", "required"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"vertices\": [\"X\", \"Z\", [-1, 0, 0]]"),
                        "constraint.center", "required"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\""), "constraint.vertices",
                        "required"),
                // unknown choices
                Arguments.of(withConstraint("\"type\": \"square\""), "constraint.type", "\"square\""),
                Arguments.of(withDataset("\"sampler\": \"random\""), "dataset.sampler", "\"random\""),
                Arguments.of(withDataset("\"hemisphere\": \"upper\""), "dataset.hemisphere", "\"upper\""),
                Arguments.of(withDataset("\"target\": \"orientation\""), "dataset.target", "\"orientation\""),
                Arguments.of(withDataset("\"inputMode\": \"twist\""), "dataset.inputMode", "\"twist\""),
                // degenerate constraints are reported at the constraint key
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\", \"vertices\": [\"X\", \"Z\"]"),
                        "constraint.vertices", "at least 3 vertices"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\","
                        + " \"vertices\": [[1, 0, 0], [1, 0, 0], [0, 0, 1]]"), "constraint.vertices", "same point"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\","
                        + " \"vertices\": [[1, 0, 0], [-1, 0, 0], [0, 0, 1]]"), "constraint.vertices", "antipodal"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": \"Y\","
                        + " \"vertices\": [[1, 1, 1], [-1, 1, -1], [1, 1, -1], [-1, 1, 1]]"),
                        "constraint.vertices", "not simple"),
                Arguments.of(withConstraint("\"type\": \"polygon\", \"center\": [1, 1, 0],"
                        + " \"vertices\": [[1, 1, 1], [-1, 1, 1], [-1, 1, -1], [1, 1, -1]]"),
                        "constraint.vertices", "boundary"));
    }

    @ParameterizedTest(name = "[{index}] {1}: {2}")
    @MethodSource("badConfigs")
    void badValueNamesItsKey(String json, String key, String fragment) {
        ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(json));

        assertThat(e).as("no exception for %s", json).isNotNull();
        assertThat(e.key()).isEqualTo(key);
        assertThat(e.getMessage()).startsWith(key + ": ").contains(fragment).doesNotContain("\n");
    }
}
