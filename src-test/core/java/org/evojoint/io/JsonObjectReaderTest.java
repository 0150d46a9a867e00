package org.evojoint.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.util.List;
import java.util.OptionalDouble;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.network.Activation;
import org.evojoint.network.NodeRole;
import org.junit.jupiter.api.Test;

/** The strict reader of configuration and net files: types, required keys, unknown keys, paths. */
class JsonObjectReaderTest {

    private static JsonObjectReader read(String json) {
        try {
            return JsonObjectReader.root(Json.parse(json), "not an object");
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new AssertionError(e);
        }
    }

    private static InvalidValueException fails(Runnable r) {
        InvalidValueException e = catchThrowableOfType(InvalidValueException.class, r::run);
        assertThat(e).isNotNull();
        assertThat(e.getMessage()).isEqualTo(e.key().isEmpty() ? e.problem() : e.key() + ": " + e.problem())
                .doesNotContain("\n");
        return e;
    }

    @Test
    void readsEveryTypeAndDefaultsAbsentAndNullKeys() {
        JsonObjectReader r = read("{\"s\": \"a\", \"n\": 2.5, \"i\": 1e3, \"b\": true, \"e\": \"tanh\", \"z\": null,"
                + " \"l\": [\"identity\", \"logistic\"]}");

        assertThat(r.string("s", "x")).isEqualTo("a");
        assertThat(r.number("n", 0)).isEqualTo(2.5);
        assertThat(r.int32("i", 0)).isEqualTo(1000);
        assertThat(r.bool("b", false)).isTrue();
        assertThat(r.choice("e", Activation.LOGISTIC, Activation.class)).isEqualTo(Activation.TANH);
        assertThat(r.optionalNumber("z")).isEqualTo(OptionalDouble.empty());
        assertThat(r.integer("absent", 7)).isEqualTo(7);
        assertThat(r.choices("l", Activation.class)).containsExactly(Activation.IDENTITY, Activation.LOGISTIC);
        r.finish();
    }

    @Test
    void unknownKeyListsTheKeysAskedFor() {
        JsonObjectReader r = read("{\"a\": 1, \"typo\": 2}");
        r.integer("a", 0);
        r.has("b");

        InvalidValueException e = fails(r::finish);

        assertThat(e.key()).isEqualTo("typo");
        assertThat(e.problem()).isEqualTo("unknown key (allowed here: a, b)");
    }

    @Test
    void allowOnlyChecksAFixedSetOfKeys() {
        JsonObjectReader r = read("{\"nodes\": [{\"id\": 1, \"colour\": \"red\"}]}");
        JsonObjectReader node = r.objects("nodes").get(0);

        InvalidValueException e = fails(() -> node.allowOnly(List.of("activation", "bias", "id")));

        assertThat(e.getMessage()).isEqualTo("nodes[0].colour: unknown key (allowed here: activation, bias, id)");
    }

    @Test
    void nestedPathsNameTheValue() {
        JsonObjectReader r = read("{\"io\": {\"target\": 3}, \"links\": [{\"weight\": \"heavy\"}]}");

        assertThat(fails(() -> r.object("io").string("target", null)).getMessage())
                .isEqualTo("io.target: must be a string, got 3");
        assertThat(fails(() -> r.objects("links").get(0).requiredNumber("weight")).getMessage())
                .isEqualTo("links[0].weight: must be a number, got the string \"heavy\"");
    }

    @Test
    void anErrorAtAnObjectItselfNamesItsPath() {
        JsonObjectReader r = read("{\"nodes\": [{\"id\": 1}, {\"id\": 1}]}");

        assertThat(r.objects("nodes").get(1).fail("node id 1 is used twice").getMessage())
                .isEqualTo("nodes[1]: node id 1 is used twice");
        assertThat(r.fail("a net needs 4 input nodes").getMessage()).isEqualTo("a net needs 4 input nodes");
    }

    @Test
    void requiredKeysAndTheirChoices() {
        JsonObjectReader r = read("{\"x\": null}");

        assertThat(fails(() -> r.requiredNumber("x")).getMessage()).isEqualTo("x: is required");
        assertThat(fails(() -> r.requiredChoice("role", NodeRole.class)).getMessage())
                .isEqualTo("role: is required (\"input\", \"hidden\", \"output\")");
        assertThat(fails(() -> r.requiredObject("io")).getMessage()).isEqualTo("io: is required");
        assertThat(fails(() -> r.objects("nodes")).getMessage()).isEqualTo("nodes: is required");
    }

    @Test
    void enumLabelsInMessagesComeFromTheEnum() {
        JsonObjectReader r = read("{\"activation\": \"relu\", \"acts\": [\"tanh\", 5]}");

        assertThat(fails(() -> r.choice("activation", null, Activation.class)).getMessage())
                .isEqualTo("activation: must be one of " + String.join(", ", Activation.labels()) + ", got \"relu\"");
        assertThat(fails(() -> r.choices("acts", Activation.class)).key()).isEqualTo("acts[1]");
    }

    @Test
    void numbersAreFiniteAndIntegersIntegral() {
        JsonObjectReader r = read("{\"big\": 1e400, \"half\": 0.5, \"huge\": 99999999999999999999,"
                + " \"tiny\": -99999999999999999999, \"wide\": 3000000000, \"arr\": 5}");

        assertThat(fails(() -> r.number("big", 0)).problem()).startsWith("must be a finite number");
        assertThat(fails(() -> r.integer("half", 0)).problem()).isEqualTo("must be an integer, got 0.5");
        assertThat(fails(() -> r.integer("huge", 0)).problem()).startsWith("is too large");
        assertThat(fails(() -> r.integer("tiny", 0)).problem()).startsWith("is too small");
        assertThat(fails(() -> r.int32("wide", 0)).problem()).isEqualTo("is too large, got 3000000000");
        assertThat(fails(() -> r.array("arr")).problem()).isEqualTo("must be an array, got 5");
    }

    @Test
    void singleValuesAreCheckedAtTheirPath() {
        JsonNode v = Json.mapper().getNodeFactory().textNode("x");

        assertThat(fails(() -> JsonObjectReader.number(v, "links[2].weight")).getMessage())
                .isEqualTo("links[2].weight: must be a number, got the string \"x\"");
        assertThat(fails(() -> JsonObjectReader.integer(null, "nodes[0].id")).getMessage())
                .isEqualTo("nodes[0].id: must be an integer, got nothing");
    }

    @Test
    void theRootMustBeAnObject() {
        InvalidValueException e = fails(() -> read("[1]"));

        assertThat(e.key()).isEmpty();
        assertThat(e.getMessage()).isEqualTo("not an object");
    }
}
