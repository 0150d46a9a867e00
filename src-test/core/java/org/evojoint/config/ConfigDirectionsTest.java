package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Directions are axis names or vectors, normalised. */
class ConfigDirectionsTest {

    private static Vec3 limbAxis(String json) {
        return ConfigReader.parse("{\"limb\": {\"axis\": " + json + "},"
                + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 10}}").limbAxis();
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {
        "\"X\"; 1; 0; 0",
        "\"Y\"; 0; 1; 0",
        "\"Z\"; 0; 0; 1",
        "[0, 0, 1]; 0; 0; 1",
        "[0, -3, 0]; 0; -1; 0",
        "[1, 1, 0]; 0.7071067811865475; 0.7071067811865475; 0",
        "[3, 0, 4]; 0.6; 0; 0.8",
        "[1e-3, 2e-3, -2e-3]; 0.3333333333333333; 0.6666666666666666; -0.6666666666666666",
        // the squared length overflows; the direction is still plain
        "[1e200, 0, 0]; 1; 0; 0",
        "[0, -1e155, 1e155]; 0; -0.7071067811865475; 0.7071067811865475"})
    void directionsAreNamedAxesOrNormalisedVectors(String json, double x, double y, double z) {
        Vec3 d = limbAxis(json);

        assertThat(d.x()).isCloseTo(x, within(1e-15));
        assertThat(d.y()).isCloseTo(y, within(1e-15));
        assertThat(d.z()).isCloseTo(z, within(1e-15));
        assertThat(d.norm()).isCloseTo(1, within(1e-15));
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {"\"X\"", "[2, 0, 0]"})
    void namedAxisAndEquivalentVectorGiveTheSameDirection(String json) {
        assertThat(limbAxis(json)).isEqualTo(Vec3.X);
    }
}
