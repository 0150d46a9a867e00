package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.io.Json;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * {@code dataset.boundaryShare} and {@code dataset.boundaryBandDeg}: absent by default and then not written (every
 * existing configuration, run directory and net writes as before), read with the band's default, written back
 * when set, and bad values or combinations refused in one line naming the key.
 */
class ConfigBoundaryFocusTest {

    private static final String CONE = "\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}";

    private static String withDataset(String keys) {
        return "{" + CONE + ", \"dataset\": {" + keys + "}}";
    }

    @Test
    void absentOrNullMeansNoneAndWritesNoNewKey() {
        for (String json : new String[] {"{" + CONE + "}", withDataset("\"boundaryShare\": null"),
            withDataset("\"boundaryShare\": null, \"boundaryBandDeg\": null")}) {
            RunConfig c = ConfigReader.parse(json);
            assertThat(c.dataset().boundaryFocus()).as(json).isEmpty();
            assertThat(ConfigWriter.toJsonString(c)).doesNotContain("boundary");
        }
    }

    @Test
    void aShareTakesTheDefaultBandAndRoundTrips() throws Exception {
        RunConfig c = ConfigReader.parse(withDataset("\"boundaryShare\": 0.3"));
        assertThat(c.dataset().boundaryFocus()).contains(new BoundaryFocus(0.3, 10));

        RunConfig set = ConfigReader.parse(withDataset("\"boundaryShare\": 0.25, \"boundaryBandDeg\": 4.5"));
        String text = ConfigWriter.toJsonString(set);
        JsonNode written = Json.parse(text).get("dataset");
        assertThat(written.get("boundaryShare").asDouble()).isEqualTo(0.25);
        assertThat(written.get("boundaryBandDeg").asDouble()).isEqualTo(4.5);
        assertThat(ConfigReader.parse(text)).isEqualTo(set);
        assertThat(ConfigWriter.toJsonString(ConfigReader.parse(text))).isEqualTo(text);
        assertThat(ConfigReader.parse(ConfigWriter.toJsonString(c))).isEqualTo(c);
    }

    static Stream<Arguments> bad() {
        return Stream.of(
                Arguments.of(withDataset("\"boundaryShare\": 1.5"), "dataset.boundaryShare",
                        "must be in [0, 1], got 1.5"),
                Arguments.of(withDataset("\"boundaryShare\": -0.5"), "dataset.boundaryShare", "got -0.5"),
                Arguments.of(withDataset("\"boundaryShare\": \"half\""), "dataset.boundaryShare", "must be a number"),
                Arguments.of(withDataset("\"boundaryShare\": 0.5, \"boundaryBandDeg\": 0"), "dataset.boundaryBandDeg",
                        "must be in (0, 90], got 0"),
                Arguments.of(withDataset("\"boundaryShare\": 0.5, \"boundaryBandDeg\": 120"),
                        "dataset.boundaryBandDeg", "got 120"),
                Arguments.of(withDataset("\"boundaryBandDeg\": 5"), "dataset.boundaryBandDeg",
                        "needs dataset.boundaryShare"),
                Arguments.of(withDataset("\"boundaryShare\": null, \"boundaryBandDeg\": 5"), "dataset.boundaryBandDeg",
                        "needs dataset.boundaryShare"),
                Arguments.of(withDataset("\"boundaryShare\": 0.5, \"invalidShare\": 0.5"), "dataset.boundaryShare",
                        "cannot be combined with dataset.invalidShare"));
    }

    @ParameterizedTest
    @MethodSource("bad")
    void aBadValueNamesItsKeyInOneLine(String json, String key, String fragment) {
        ConfigException e = catchThrowableOfType(() -> ConfigReader.parse(json), ConfigException.class);
        assertThat(e).isNotNull();
        assertThat(e.key()).isEqualTo(key);
        assertThat(e.getMessage()).startsWith(key + ": ").contains(fragment).doesNotContain("\n");
    }

    @Test
    void everyCommittedResolvedConfigurationAndNetProvenanceWritesAsItIs() throws Exception {
        Path root = Samples.dir().getParent();
        List<Path> configs;
        try (Stream<Path> s = Stream.concat(Files.walk(root.resolve("results")), Files.walk(Samples.dir()))) {
            configs = s.filter(p -> p.getFileName().toString().equals("config.json")).sorted().toList();
        }
        assertThat(configs).isNotEmpty();
        for (Path p : configs) {
            assertThat(ConfigWriter.toJsonString(ConfigReader.read(p))).as(p.toString())
                    .isEqualTo(Files.readString(p));
        }
        List<Path> nets;
        try (Stream<Path> s = Files.list(Samples.dir().resolve("nets"))) {
            nets = s.filter(p -> p.toString().endsWith(".net.json")).sorted().toList();
        }
        assertThat(nets).isNotEmpty();
        for (Path p : nets) {
            JsonNode config = Json.readTree(p).get("provenance").get("config");
            // as text: the numbers read back as nodes of other types than the writer's
            assertThat(ConfigWriter.toJson(ConfigReader.fromJson(config)).toString()).as(p.toString())
                    .isEqualTo(config.toString());
        }
    }
}
