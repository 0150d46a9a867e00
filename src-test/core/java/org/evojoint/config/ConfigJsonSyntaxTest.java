package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;

import org.evojoint.io.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Malformed JSON is reported with its position, in one line. */
class ConfigJsonSyntaxTest {

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "trailing comma       | {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20,}}           | 1 | 49",
        "duplicate key        | {\"constraint\": {\"type\": \"cone\", \"type\": \"cone\"}}            | 1 | ",
        "trailing garbage     | {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}} x           | 1 | ",
        "second document      | {\"name\": \"a\"}\\n{\"name\": \"b\"}                                 | 2 | ",
        "unclosed object      | {\"constraint\": {\"type\": \"cone\"                                  | 1 | ",
        "NaN literal          | {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": NaN}}            | 1 | ",
        "single quotes        | {'constraint': 1}                                                     | 1 | ",
        "comment              | {\"constraint\": 1 /* c */}                                           | 1 | "})
    void malformedJsonNamesLineAndColumn(String what, String json, int line, Integer column) {
        String text = json.replace("\\n", "\n");

        ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(text));

        assertThat(e).as(what).isNotNull();
        assertThat(e.getMessage()).startsWith("malformed JSON at line " + line + ", column ")
                .doesNotContain("\n");
        if (column != null) {
            assertThat(e.getMessage()).startsWith("malformed JSON at line " + line + ", column " + column + ":");
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "NaN             | {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": NaN}}             | constraint.radiusDeg is NaN",
        "Infinity        | {\"training\": {\"maxStep\": Infinity}}                                  | training.maxStep is Infinity",
        "-Infinity       | {\"training\": {\"stopError\": -Infinity}}                               | training.stopError is -Infinity",
        "in an array     | {\"limb\": {\"axis\": [0, NaN, 1]}}                                     | limb.axis[1] is NaN",
        "at the top      | {\"name\": NaN}                                                          | name is NaN"})
    void nanAndInfinitySayJsonHasNoneAndNameTheKey(String what, String json, String fragment) {
        ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(json));

        assertThat(e.getMessage()).startsWith("malformed JSON at line 1, column ")
                .contains("JSON has no NaN or Infinity", fragment)
                .doesNotContain("enable", "JsonReadFeature", "ALLOW_NON_NUMERIC", "\n");
    }

    @Test
    void hugeNumberThatOverflowsIsNotFinite() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 1e400}}"));

        assertThat(e.key()).isEqualTo("constraint.radiusDeg");
        assertThat(e.getMessage()).contains("must be a finite number");
    }

    @Test
    void duplicateKeyMessageNamesTheKey() {
        ConfigException e = catchThrowableOfType(ConfigException.class,
                () -> ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"type\": \"cone\"}}"));

        assertThat(e.getMessage()).contains("type").containsIgnoringCase("duplicate");
    }

    @Test
    void emptyDocumentIsReported() {
        for (String text : new String[] {"", "   \n\t "}) {
            ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(text));

            assertThat(e.getMessage()).startsWith("malformed JSON").contains("empty");
        }
    }

    @Test
    void documentThatIsNotAnObjectIsRefused() {
        ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse("[1, 2]"));

        assertThat(e.key()).isEmpty();
        assertThat(e.getMessage()).contains("JSON object");
    }

    @Test
    void malformedFileNamesTheFileLineAndColumn(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, "{\n  \"constraint\": {\"type\": \"cone\",, \"radiusDeg\": 20}\n}\n");

        InputFileException e = catchThrowableOfType(InputFileException.class, () -> ConfigReader.read(f));

        assertThat(e.getMessage()).startsWith(f + ": malformed JSON at line 2, column ");
        assertThat(e.path()).isEqualTo(f);
    }

    @Test
    void missingFileIsReported(@TempDir Path dir) {
        Path f = dir.resolve("absent.json");

        InputFileException e = catchThrowableOfType(InputFileException.class, () -> ConfigReader.read(f));

        assertThat(e.getMessage()).isEqualTo(f + ": no such file");
    }
}
