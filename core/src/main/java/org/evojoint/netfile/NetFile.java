package org.evojoint.netfile;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.io.JsonObjectReader;
import org.evojoint.metrics.DeadZone;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.NodeRole;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;

/**
 * A trained network as a self-contained, versioned JSON file ({@code docs/net-format.md}): the network, what
 * its inputs and outputs mean, the constraint it models, and where it came from.
 *
 * <p>Gains are folded into the weights before writing, so the file's arithmetic is exactly "activation(bias +
 * sum of weight x source)". Doubles are written in full precision; loading a file and evaluating it reproduces
 * the outputs of {@link #network()} bit for bit.
 *
 * <p>Nodes may appear in the file in any topological order (inputs interleaved with hidden nodes, say). Internally
 * they are reordered to inputs, hidden nodes, outputs, each group in file order, and every node sums its incoming
 * links in that internal order of their sources, whatever order the file lists the links in: the order
 * {@code docs/net-format.md} specifies for re-implementations. Files written here already list nodes and links
 * in that order.
 *
 * <p>Reading is strict, by the configuration files' reader ({@link JsonObjectReader}): an unknown key (outside
 * {@code provenance}) is an error, so a misspelt key or a file from a newer writer is refused rather than half
 * understood; missing keys, wrong types, non-finite numbers and unknown labels are errors naming the key.
 *
 * <p>Immutable: the provenance is copied in and out.
 *
 * @param network    the network (gain 1 everywhere: any gains are folded here)
 * @param target     what the outputs represent
 * @param targetHemisphere which of the two quaternions of each corrected orientation the outputs were trained to
 *                   give ({@code io.targetHemisphere}, version 3; a file without it means {@code input})
 * @param inputMode  what the network is fed for an orientation {@code q}: {@code q} or its swing
 *                   ({@code io.inputMode}; a file without it, as every version-1 file, means {@code quaternion})
 * @param limbAxis   the limb's rest direction (normalised here)
 * @param constraint the constraint the network was trained on
 * @param provenance free-form metadata (resolved configuration, seed, fitness, metrics, ...)
 * @param deadZone   the smooth dead zone applied to the network's correction ({@code io.deadZone}, version 4;
 *                   a file without it means {@link DeadZone#NONE})
 */
public record NetFile(Network network, TargetKind target, TargetHemisphere targetHemisphere, InputMode inputMode,
                      Vec3 limbAxis, ConstraintConfig constraint, ObjectNode provenance, DeadZone deadZone) {

    public static final String FORMAT = "evojoint-net";
    /**
     * The newest version, written for nets with input mode {@code direction} (a new {@code io.inputMode} label,
     * which an older reader refuses); the others are written as version 5 (target {@code endpoint}, a new
     * {@code io.target} label), 4 (a dead zone, {@code io.deadZone}), 3 (targets on the canonical hemisphere,
     * {@code io.targetHemisphere}) or 2, byte for byte as before those keys, and every older version is read.
     */
    public static final int VERSION = 6;
    /** The version of nets with target {@code endpoint} and without input mode {@code direction}. */
    public static final int VERSION_ENDPOINT = 5;
    /** The version of nets with a dead zone and without target {@code endpoint}. */
    public static final int VERSION_DEAD_ZONE = 4;
    /** The version of nets without a dead zone whose targets are on the canonical hemisphere. */
    public static final int VERSION_CANONICAL_HEMISPHERE = 3;
    /** The version of nets whose targets are on the input's hemisphere. */
    public static final int VERSION_INPUT_HEMISPHERE = 2;
    /** The quaternion components, in the order of the four inputs and of the four outputs. */
    public static final List<String> COMPONENTS = List.of("w", "x", "y", "z");
    private static final JsonNodeFactory F = JsonNodeFactory.instance;
    private static final List<String> TOP_KEYS = List.of("format", "version", "nodes", "links", "io", "constraint",
            "provenance");
    private static final List<String> NODE_KEYS = List.of("id", "role", "name", "activation", "bias");
    private static final List<String> LINK_KEYS = List.of("from", "to", "weight");
    private static final List<String> IO_KEYS_V1 = List.of("inputs", "outputs", "target", "limbAxis");
    private static final List<String> IO_KEYS_V2 = List.of("inputs", "outputs", "target", "inputMode", "limbAxis");
    private static final List<String> IO_KEYS_V3 = List.of("inputs", "outputs", "target", "targetHemisphere",
            "inputMode", "limbAxis");
    private static final List<String> IO_KEYS = List.of("inputs", "outputs", "target", "targetHemisphere",
            "inputMode", "limbAxis", "deadZone");
    private static final List<String> DEAD_ZONE_KEYS = List.of("startDeg", "endDeg");
    /** {@link #COMPONENTS} as the JSON array {@code io.inputs} and {@code io.outputs} may give. */
    private static final ArrayNode COMPONENT_ARRAY = F.arrayNode().add("w").add("x").add("y").add("z");

    public NetFile {
        Objects.requireNonNull(target, "target");
        Objects.requireNonNull(targetHemisphere, "targetHemisphere");
        Objects.requireNonNull(inputMode, "inputMode");
        Objects.requireNonNull(constraint, "constraint");
        Objects.requireNonNull(deadZone, "deadZone");
        if (target == TargetKind.ENDPOINT && targetHemisphere != TargetHemisphere.INPUT) {
            throw new IllegalArgumentException("io.targetHemisphere: \"" + targetHemisphere.label() + "\" cannot be"
                    + " combined with io.target \"endpoint\" (a limb direction has no second quaternion)");
        }
        network = network.foldGains();
        if (network.topology().inputCount() != 4 || network.topology().outputCount() != 4) {
            throw new IllegalArgumentException("evojoint nets have 4 inputs and 4 outputs");
        }
        // directions are stored as given and normalised when read: normalising here makes write-then-read give
        // an equal record (normalising is idempotent)
        limbAxis = limbAxis.normalize();
        constraint = normalized(constraint);
        provenance = provenance == null ? F.objectNode() : provenance.deepCopy();
    }

    /** A net without a dead zone ({@link DeadZone#NONE}). */
    public NetFile(Network network, TargetKind target, TargetHemisphere targetHemisphere, InputMode inputMode,
                   Vec3 limbAxis, ConstraintConfig constraint, ObjectNode provenance) {
        this(network, target, targetHemisphere, inputMode, limbAxis, constraint, provenance, DeadZone.NONE);
    }

    /**
     * The network's raw outputs for the patterns of {@code set}, component-major, the network fed as its input mode
     * says (the inputs, their swings, or their limb directions): what evaluating or applying the net starts from,
     * before any dead zone.
     */
    public double[][] outputs(PatternSet set) {
        double[][] fed = inputMode.fedInputs(set, target, targetHemisphere, limbAxis);
        return network.forward(fed, set.size());
    }

    /** The same net with the dead zone {@code zone} (replacing any it had). */
    public NetFile withDeadZone(DeadZone zone) {
        return new NetFile(network, target, targetHemisphere, inputMode, limbAxis, constraint, provenance, zone);
    }

    /** A net whose targets are on the input's hemisphere ({@link TargetHemisphere#INPUT}). */
    public NetFile(Network network, TargetKind target, InputMode inputMode, Vec3 limbAxis,
                   ConstraintConfig constraint, ObjectNode provenance) {
        this(network, target, TargetHemisphere.INPUT, inputMode, limbAxis, constraint, provenance);
    }

    /** A net fed the orientation itself ({@link InputMode#QUATERNION}), the paper's input. */
    public NetFile(Network network, TargetKind target, Vec3 limbAxis, ConstraintConfig constraint,
                   ObjectNode provenance) {
        this(network, target, InputMode.QUATERNION, limbAxis, constraint, provenance);
    }

    /** The same constraint with unit directions; a degenerate one is refused here rather than when it is used. */
    private static ConstraintConfig normalized(ConstraintConfig c) {
        c.build(); // throws InvalidConstraintException (an IllegalArgumentException) for a degenerate constraint
        return c.withUnitDirections();
    }

    /** A copy of the provenance (the record stays immutable). */
    @Override
    public ObjectNode provenance() {
        return provenance.deepCopy();
    }

    /** The joint the network models. */
    public Joint joint() {
        return new Joint(Limb.along(limbAxis), constraint.build());
    }

    public void write(Path path) {
        AtomicFiles.writeString(path, Json.write(toJson()));
    }

    public ObjectNode toJson() {
        Topology t = network.topology();
        ObjectNode root = F.objectNode();
        root.put("format", FORMAT);
        root.put("version", inputMode == InputMode.DIRECTION ? VERSION : target == TargetKind.ENDPOINT
                ? VERSION_ENDPOINT : deadZone.active() ? VERSION_DEAD_ZONE
                : targetHemisphere == TargetHemisphere.INPUT ? VERSION_INPUT_HEMISPHERE : VERSION_CANONICAL_HEMISPHERE);
        ArrayNode nodes = root.putArray("nodes");
        int firstOutput = t.nodeCount() - t.outputCount();
        for (int j = 0; j < t.nodeCount(); j++) {
            ObjectNode n = nodes.addObject();
            n.put("id", t.nodeId(j));
            n.put("role", t.role(j).label());
            if (j < t.inputCount()) {
                n.put("name", COMPONENTS.get(j));
                continue;
            }
            if (j >= firstOutput) {
                n.put("name", COMPONENTS.get(j - firstOutput));
            }
            n.put("activation", t.activation(j).label());
            n.put("bias", network.bias(j));
        }
        // the topology keeps links sorted by (target, source), the summation order, so the file lists them so too
        ArrayNode links = root.putArray("links");
        for (int l = 0; l < t.linkCount(); l++) {
            ObjectNode o = links.addObject();
            o.put("from", t.nodeId(t.from(l)));
            o.put("to", t.nodeId(t.to(l)));
            o.put("weight", network.weight(l));
        }
        ObjectNode io = root.putObject("io");
        ArrayNode ins = io.putArray("inputs"), outs = io.putArray("outputs");
        for (String c : COMPONENTS) {
            ins.add(c);
            outs.add(c);
        }
        io.put("target", target.label());
        if (targetHemisphere != TargetHemisphere.INPUT) {
            io.put("targetHemisphere", targetHemisphere.label());
        }
        io.put("inputMode", inputMode.label());
        io.set("limbAxis", ConfigWriter.direction(limbAxis));
        if (deadZone.active()) {
            ObjectNode dz = io.putObject("deadZone");
            dz.put("startDeg", deadZone.startDeg());
            dz.put("endDeg", deadZone.endDeg());
        }
        root.set("constraint", ConfigWriter.constraint(constraint));
        root.set("provenance", provenance.deepCopy());
        return root;
    }

    public static NetFile read(Path path) {
        return fromJson(Json.readTree(path), path);
    }

    /** Parses a net document; every problem is an {@link InputFileException} naming {@code source}. */
    public static NetFile fromJson(JsonNode root, Path source) {
        try {
            return parse(JsonObjectReader.root(root, "a net file is a JSON object"));
        } catch (IllegalArgumentException e) { // InvalidValueException, and a degenerate constraint's exception
            throw new InputFileException(source, e.getMessage());
        }
    }

    private static NetFile parse(JsonObjectReader top) {
        // format and version first: a file of another kind or version should say so, not list unknown keys
        JsonNode format = top.value("format");
        if (format == null || !format.isTextual() || !FORMAT.equals(format.asText())) {
            throw top.fail("not an evojoint net file (\"format\" is "
                    + (format == null ? "missing" : format.toString()) + ", expected \"" + FORMAT + "\")");
        }
        long version = top.requiredInteger("version");
        if (version < 1 || version > VERSION) {
            throw top.fail("net format version " + version + " is not supported (this"
                    + " evojoint reads versions 1 to " + VERSION + ")");
        }
        top.allowOnly(TOP_KEYS);
        Parsed net = network(top.objects("nodes"), top.objects("links"));
        JsonObjectReader io = top.requiredObject("io");
        io.allowOnly(version == 1 ? IO_KEYS_V1 : version == 2 ? IO_KEYS_V2 : version == 3 ? IO_KEYS_V3 : IO_KEYS);
        components(io, "inputs");
        components(io, "outputs");
        TargetKind target = io.requiredChoice("target", TargetKind.class);
        if (target == TargetKind.ENDPOINT && version < VERSION_ENDPOINT) {
            // the label is version 5's: an older file with it was not written by an evojoint that knew its meaning
            throw io.fail("target", "\"endpoint\" needs net format version " + VERSION_ENDPOINT + ", the file is"
                    + " version " + version);
        }
        TargetHemisphere hemisphere = io.choice("targetHemisphere", TargetHemisphere.INPUT, TargetHemisphere.class);
        InputMode mode = io.choice("inputMode", InputMode.QUATERNION, InputMode.class);
        if (mode == InputMode.DIRECTION && version < VERSION) {
            throw io.fail("inputMode", "\"direction\" needs net format version " + VERSION + ", the file is version "
                    + version);
        }
        Vec3 limbAxis = ConfigReader.requiredDirection(io, "limbAxis");
        DeadZone zone = deadZone(io);
        ConstraintConfig constraint = ConfigReader.constraint(top.requiredObject("constraint"), limbAxis);
        JsonNode prov = top.value("provenance"); // free-form: only its being an object is checked
        if (prov != null) {
            JsonObjectReader.of(prov, "provenance");
        }
        ObjectNode provenance = (ObjectNode) prov;
        return new NetFile(Network.of(net.topology, net.params), target, hemisphere, mode, limbAxis, constraint,
                provenance, zone);
    }

    /** The optional {@code io.deadZone}: {@code {"startDeg": a, "endDeg": b}}, {@code 0 <= a < b <= 180}. */
    private static DeadZone deadZone(JsonObjectReader io) {
        if (!io.has("deadZone")) {
            return DeadZone.NONE;
        }
        JsonObjectReader dz = io.requiredObject("deadZone");
        dz.allowOnly(DEAD_ZONE_KEYS);
        double start = dz.requiredNumber("startDeg"), end = dz.requiredNumber("endDeg");
        if (!(start >= 0 && start < end && end <= 180)) {
            throw dz.fail("must have 0 <= startDeg < endDeg <= 180, got startDeg " + start + " and endDeg " + end);
        }
        return new DeadZone(start, end);
    }

    private record Parsed(Topology topology, double[] params) {
    }

    /**
     * The network of the {@code nodes} and {@code links} arrays. Nodes are validated in file order; the internal
     * order is inputs, hidden, outputs, each in file order. That order is topological whenever the file's is,
     * because inputs receive no links and outputs feed only later outputs.
     */
    private static Parsed network(List<JsonObjectReader> nodes, List<JsonObjectReader> links) {
        int n = nodes.size();
        Map<Integer, Integer> position = new HashMap<>();
        NodeRole[] role = new NodeRole[n];
        Activation[] act = new Activation[n];
        double[] bias = new double[n];
        int[] id = new int[n];
        String[] name = new String[n];
        List<Integer> in = new ArrayList<>(), hid = new ArrayList<>(), out = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            JsonObjectReader node = nodes.get(i);
            node.allowOnly(NODE_KEYS);
            id[i] = node.requiredInt32("id");
            if (position.put(id[i], i) != null) {
                throw node.fail("node id " + id[i] + " is used twice");
            }
            role[i] = node.requiredChoice("role", NodeRole.class);
            name[i] = node.string("name", null);
            if (role[i] == NodeRole.INPUT) {
                if (node.has("activation") || node.has("bias")) {
                    throw node.fail("an input node has no activation or bias");
                }
            } else {
                act[i] = node.requiredChoice("activation", Activation.class);
                bias[i] = node.requiredNumber("bias");
            }
            (role[i] == NodeRole.INPUT ? in : role[i] == NodeRole.HIDDEN ? hid : out).add(i);
        }
        if (in.size() != 4 || out.size() != 4) {
            throw new InvalidValueException("", "a net needs 4 input and 4 output nodes, got " + in.size() + " and "
                    + out.size());
        }
        checkNames(nodes, name, in, NodeRole.INPUT);
        checkNames(nodes, name, out, NodeRole.OUTPUT);
        List<Integer> order = new ArrayList<>(in);
        order.addAll(hid);
        order.addAll(out);
        int[] internal = new int[n];
        for (int k = 0; k < n; k++) {
            internal[order.get(k)] = k;
        }
        int m = links.size();
        int[] from = new int[m], to = new int[m];
        double[] weight = new double[m];
        Set<Long> seen = new HashSet<>();
        for (int l = 0; l < m; l++) {
            JsonObjectReader link = links.get(l);
            link.allowOnly(LINK_KEYS);
            int f = nodeRef(link, "from", position);
            int t = nodeRef(link, "to", position);
            if (role[t] == NodeRole.INPUT) {
                throw link.fail("input node " + id[t] + " cannot receive a link");
            }
            if (role[f] == NodeRole.OUTPUT && role[t] != NodeRole.OUTPUT) {
                throw link.fail("output node " + id[f] + " feeds hidden node " + id[t]
                        + ", which evojoint nets do not allow (outputs may feed only later outputs)");
            }
            if (f >= t) {
                throw link.fail("link " + id[f] + " -> " + id[t] + " does not go from an earlier node to a"
                        + " later one (nodes must be listed in a topological order)");
            }
            if (!seen.add(((long) f << 32) | t)) {
                throw link.fail("link " + id[f] + " -> " + id[t] + " appears twice");
            }
            from[l] = internal[f];
            to[l] = internal[t];
            weight[l] = link.requiredNumber("weight");
        }
        Activation[] iAct = new Activation[n];
        int[] iId = new int[n];
        for (int k = 0; k < n; k++) {
            iAct[k] = act[order.get(k)];
            iId[k] = id[order.get(k)];
        }
        Topology top = new Topology(4, 4, iAct, null, iId, from, to); // sorts the links by (target, source)
        double[] params = new double[top.parameterCount()];
        for (int l = 0; l < m; l++) {
            params[top.linkIndex(from[l], to[l])] = weight[l];
        }
        for (int k = 4; k < n; k++) {
            params[top.biasIndex(k)] = bias[order.get(k)];
        }
        return new Parsed(top, params);
    }

    /** Optional {@code ["w", "x", "y", "z"]} at {@code key}: the only component order evojoint nets have. */
    private static void components(JsonObjectReader io, String key) {
        JsonNode v = io.value(key);
        if (v != null && !v.equals(COMPONENT_ARRAY)) {
            throw io.fail(key, "must be [\"" + String.join("\", \"", COMPONENTS) + "\"], got " + v);
        }
    }

    /** The optional names of the inputs (outputs), in node order, must be w, x, y, z. */
    private static void checkNames(List<JsonObjectReader> nodes, String[] name, List<Integer> group, NodeRole role) {
        for (int k = 0; k < group.size(); k++) {
            int i = group.get(k);
            if (name[i] != null && !name[i].equals(COMPONENTS.get(k))) {
                throw nodes.get(i).fail("the " + role.label() + " nodes in node order are " + String.join(", ",
                        COMPONENTS) + ", so this one is \"" + COMPONENTS.get(k) + "\", but its name is \"" + name[i]
                        + "\"");
            }
        }
    }

    /** The position in the file of the node whose id is at {@code key} of {@code link}. */
    private static int nodeRef(JsonObjectReader link, String key, Map<Integer, Integer> position) {
        int ref = link.requiredInt32(key);
        Integer p = position.get(ref);
        if (p == null) {
            throw link.fail(key, "there is no node " + ref);
        }
        return p;
    }
}
