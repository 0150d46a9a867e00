package org.evojoint.netfile;

import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Consumer;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Every malformed net file is an {@link InputFileException} whose one-line message names the file and the problem. */
class NetFileErrorsTest {

    private static final Path SOURCE = Path.of("bad-net.json");

    @TempDir
    Path dir;

    /** A valid document: 4 inputs (ids 0-3), tanh hidden nodes 4 and 5, identity outputs 6-9, layered links. */
    private static ObjectNode valid() {
        Topology t = Topology.layered(4, 2, 4, Activation.TANH, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = 0.1 * (i + 1);
        }
        return new NetFile(Network.of(t, p), TargetKind.CORRECTION, Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 20),
                null).toJson();
    }

    private static ObjectNode node(ObjectNode doc, int i) {
        return (ObjectNode) doc.get("nodes").get(i);
    }

    private static ObjectNode link(ObjectNode doc, int i) {
        return (ObjectNode) doc.get("links").get(i);
    }

    private static void addLink(ObjectNode doc, int from, int to, double weight) {
        ((ArrayNode) doc.get("links")).addObject().put("from", from).put("to", to).put("weight", weight);
    }

    /** Adds {@code io.deadZone} to {@code doc} and returns that object. */
    private static ObjectNode deadZone(ObjectNode doc, double start, double end) {
        return ((ObjectNode) doc.get("io")).putObject("deadZone").put("startDeg", start).put("endDeg", end);
    }

    private static Arguments bad(String what, String fragment, Consumer<ObjectNode> change) {
        return Arguments.of(what, fragment, change);
    }

    static Stream<Arguments> malformed() {
        return Stream.of(
                bad("wrong format", "not an evojoint net file (\"format\" is \"evojoint-config\"",
                        d -> d.put("format", "evojoint-config")),
                bad("no format", "\"format\" is missing", d -> d.remove("format")),
                bad("version 7", "net format version 7 is not supported (this evojoint reads versions 1 to 6)",
                        d -> d.put("version", 7)),
                bad("a direction input in a version-5 file", "io.inputMode: \"direction\" needs net format version"
                        + " 6, the file is version 5", d -> ((ObjectNode) d.put("version", 5).get("io"))
                                .put("inputMode", "direction")),
                bad("an endpoint target in a version-4 file", "io.target: \"endpoint\" needs net format version 5,"
                        + " the file is version 4", d -> ((ObjectNode) d.put("version", 4).get("io"))
                                .put("target", "endpoint")),
                bad("an endpoint target on the canonical hemisphere", "io.targetHemisphere: \"canonical\" cannot be"
                        + " combined with io.target \"endpoint\"", d -> ((ObjectNode) d.put("version", 5).get("io"))
                                .put("target", "endpoint").put("targetHemisphere", "canonical")),
                bad("a dead zone in a version-3 file", "io.deadZone: unknown key",
                        d -> deadZone(d.put("version", 3), 1, 2)),
                bad("a dead zone ending at its start", "io.deadZone: must have 0 <= startDeg < endDeg <= 180, got"
                        + " startDeg 2.0 and endDeg 2.0", d -> deadZone(d.put("version", 4), 2, 2)),
                bad("a dead zone starting below 0", "io.deadZone: must have 0 <= startDeg < endDeg <= 180",
                        d -> deadZone(d.put("version", 4), -1, 2)),
                bad("a dead zone ending beyond 180", "io.deadZone: must have 0 <= startDeg < endDeg <= 180",
                        d -> deadZone(d.put("version", 4), 1, 181)),
                bad("a dead zone without its end", "io.deadZone.endDeg: ",
                        d -> ((ObjectNode) d.put("version", 4).get("io")).putObject("deadZone").put("startDeg", 1)),
                bad("a dead zone with an unknown key", "io.deadZone.widthDeg: unknown key",
                        d -> deadZone(d.put("version", 4), 1, 2).put("widthDeg", 1)),
                bad("a dead zone as a number", "io.deadZone: must be an object",
                        d -> ((ObjectNode) d.put("version", 4).get("io")).put("deadZone", 3)),
                bad("a target hemisphere in a version-2 file", "io.targetHemisphere: unknown key",
                        d -> ((ObjectNode) d.get("io")).put("targetHemisphere", "canonical")),
                bad("an unknown target hemisphere",
                        "io.targetHemisphere: must be one of input, canonical, got \"north\"",
                        d -> ((ObjectNode) d.put("version", 3).get("io")).put("targetHemisphere", "north")),
                bad("version 0", "net format version 0 is not supported", d -> d.put("version", 0)),
                bad("an input mode in a version-1 file", "io.inputMode: unknown key",
                        d -> d.put("version", 1)),
                bad("an unknown input mode", "io.inputMode: must be one of swing, quaternion, direction, got \"twist\"",
                        d -> ((ObjectNode) d.get("io")).put("inputMode", "twist")),
                bad("an input mode that is not a string",
                        "io.inputMode: must be a string (\"swing\", \"quaternion\", \"direction\"), got 1",
                        d -> ((ObjectNode) d.get("io")).put("inputMode", 1)),
                bad("version that wraps to 1 as an int", "version 4294967297 is not supported",
                        d -> d.put("version", 4294967297L)),
                bad("version as a string", "version: must be an integer, got the string \"1\"",
                        d -> d.put("version", "1")),
                bad("missing nodes", "nodes: is required", d -> d.remove("nodes")),
                bad("nodes not an array", "nodes: must be an array, got the string \"all\"",
                        d -> d.put("nodes", "all")),
                bad("missing links", "links: is required", d -> d.remove("links")),
                bad("duplicate ids", "nodes[5]: node id 4 is used twice", d -> node(d, 5).put("id", 4)),
                bad("id not an integer", "nodes[2].id: must be an integer, got 2.5", d -> node(d, 2).put("id", 2.5)),
                bad("unknown role", "nodes[4].role: must be one of input, hidden, output,"
                        + " got \"bias\"", d -> node(d, 4).put("role", "bias")),
                bad("unknown activation", "nodes[4].activation: must be one of logistic, tanh, identity, got \"relu\"",
                        d -> node(d, 4).put("activation", "relu")),
                bad("hidden node without bias", "nodes[5].bias: is required",
                        d -> node(d, 5).remove("bias")),
                bad("input with a bias", "nodes[1]: an input node has no activation or bias",
                        d -> node(d, 1).put("bias", 0.5)),
                bad("3 inputs", "a net needs 4 input and 4 output nodes, got 3 and 4",
                        d -> node(d, 3).put("role", "hidden").put("activation", "tanh").put("bias", 0)),
                bad("5 outputs", "got 4 and 5", d -> node(d, 5).put("role", "output").put("name", "v")),
                bad("input names out of order", "nodes[0]: the input nodes in node order are w, x, y, z, so this one"
                        + " is \"w\", but its name is \"x\"", d -> node(d, 0).put("name", "x")),
                bad("link to an input", "links[16]: input node 1 cannot receive a link", d -> addLink(d, 0, 1, 1)),
                bad("backward link", "links[16]: link 5 -> 4 does not go from an earlier node to a later one",
                        d -> addLink(d, 5, 4, 1)),
                bad("self link", "link 4 -> 4 does not go from an earlier node", d -> addLink(d, 4, 4, 1)),
                bad("unknown node reference", "links[16].from: there is no node 99", d -> addLink(d, 99, 6, 1)),
                bad("unknown target", "links[0].to: there is no node 42", d -> link(d, 0).put("to", 42)),
                bad("duplicate link", "links[16]: link 0 -> 4 appears twice", d -> addLink(d, 0, 4, 2)),
                bad("weight as a string", "links[3].weight: must be a number, got the string \"0.5\"",
                        d -> link(d, 3).put("weight", "0.5")),
                bad("infinite weight", "links[3].weight: must be a finite number, got Infinity",
                        d -> link(d, 3).put("weight", Double.POSITIVE_INFINITY)),
                bad("missing weight", "links[0].weight: is required",
                        d -> link(d, 0).remove("weight")),
                bad("output feeding a hidden node", "links[16]: output node 6 feeds hidden node 5",
                        d -> addLink(d, 6, 5, 1)),
                bad("misspelt link key", "links[2].weigth: unknown key (allowed here: from, to, weight)",
                        d -> link(d, 2).set("weigth", link(d, 2).remove("weight"))),
                bad("unknown top-level key", "comment: unknown key", d -> d.put("comment", "hello")),
                bad("missing io", "io: is required", d -> d.remove("io")),
                bad("bad target", "io.target: must be one of correction, corrected, endpoint, got \"corection\"",
                        d -> ((ObjectNode) d.get("io")).put("target", "corection")),
                bad("inputs in another order",
                        "io.inputs: must be [\"w\", \"x\", \"y\", \"z\"], got [\"x\",\"y\",\"z\",\"w\"]",
                        d -> ((ObjectNode) d.get("io")).putArray("inputs").add("x").add("y").add("z").add("w")),
                bad("missing limb axis", "io.limbAxis: is required",
                        d -> ((ObjectNode) d.get("io")).remove("limbAxis")),
                bad("bad limb axis", "io.limbAxis: must be \"X\", \"Y\", \"Z\" or [x, y, z], got \"Q\"",
                        d -> ((ObjectNode) d.get("io")).put("limbAxis", "Q")),
                bad("missing constraint", "constraint: is required", d -> d.remove("constraint")),
                bad("degenerate cone", "constraint.radiusDeg: must be in (0, 180), got 180",
                        d -> ((ObjectNode) d.get("constraint")).put("radiusDeg", 180)),
                bad("degenerate polygon", "constraint.vertices: ", d -> d.set("constraint", polygon())),
                bad("unknown constraint key", "constraint.radius: unknown key",
                        d -> ((ObjectNode) d.get("constraint")).put("radius", 20)),
                bad("provenance not an object", "provenance: must be an object, got 3", d -> d.put("provenance", 3)));
    }

    /** A self-intersecting "bow-tie" polygon. */
    private static ObjectNode polygon() {
        ObjectNode c = Json.mapper().createObjectNode();
        c.put("type", "polygon").put("center", "Y");
        ArrayNode v = c.putArray("vertices");
        v.addArray().add(1).add(1).add(1);
        v.addArray().add(-1).add(1).add(-1);
        v.addArray().add(1).add(1).add(-1);
        v.addArray().add(-1).add(1).add(1);
        return c;
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("malformed")
    void isRefusedWithAMessageNamingTheProblem(String what, String fragment, Consumer<ObjectNode> change) {
        ObjectNode doc = valid();
        NetFile.fromJson(doc, SOURCE); // the unchanged document is fine
        change.accept(doc);

        assertThatThrownBy(() -> NetFile.fromJson(doc, SOURCE))
                .isInstanceOf(InputFileException.class)
                .hasMessageStartingWith(SOURCE + ": ")
                .hasMessageContaining(fragment)
                .hasMessageNotContaining("\n");
    }

    @Test
    void notJsonIsAnInputFileError() throws Exception {
        Path f = Files.writeString(dir.resolve("net.json"), "{\"format\": \"evojoint-net\",\n  \"version\": 1,,}\n");

        assertThatThrownBy(() -> NetFile.read(f)).isInstanceOf(InputFileException.class)
                .hasMessageStartingWith(f + ": malformed JSON at line 2");
    }

    @Test
    void aJsonArrayIsNotANetFile() throws Exception {
        Path f = Files.writeString(dir.resolve("net.json"), "[1, 2]");

        assertThatThrownBy(() -> NetFile.read(f)).isInstanceOf(InputFileException.class)
                .hasMessage(f + ": a net file is a JSON object");
    }

    @Test
    void weightBeyondDoubleRangeIsRefused() throws Exception {
        String text = Json.write(valid()).replaceFirst("\"weight\" : [^,\\n]+", "\"weight\" : 1e400");
        Path f = Files.writeString(dir.resolve("net.json"), text);

        assertThatThrownBy(() -> NetFile.read(f)).isInstanceOf(InputFileException.class)
                .hasMessageContaining("links[0].weight: must be a finite number");
    }

    @Test
    void missingAndEmptyFiles() throws Exception {
        Path missing = dir.resolve("none.json"), empty = Files.writeString(dir.resolve("empty.json"), "");

        assertThatThrownBy(() -> NetFile.read(missing)).isInstanceOf(InputFileException.class)
                .hasMessage(missing + ": no such file");
        assertThatThrownBy(() -> NetFile.read(empty)).isInstanceOf(InputFileException.class)
                .hasMessageContaining("empty");
    }

    @Test
    void theValidDocumentNamesItsComponents() {
        ObjectNode doc = valid();

        assertThat(doc.get("io").get("inputs").toString()).isEqualTo("[\"w\",\"x\",\"y\",\"z\"]");
        assertThat(node(doc, 6).get("name").asText()).isEqualTo("w");
        assertThat(doc.get("links").size()).isEqualTo(16);
    }
}
