package org.evojoint.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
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
import org.evojoint.dataset.TargetKind;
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
 * the outputs of the network that was written, bit for bit.
 *
 * @param network    the network (gain 1 everywhere)
 * @param target     what the outputs represent
 * @param limbAxis   the limb's rest direction
 * @param constraint the constraint the network was trained on
 * @param provenance free-form metadata (resolved configuration, seed, fitness, metrics, ...)
 */
public record NetFile(Network network, TargetKind target, Vec3 limbAxis, ConstraintConfig constraint,
                      ObjectNode provenance) {

    public static final String FORMAT = "evojoint-net";
    public static final int VERSION = 1;
    private static final String[] COMPONENTS = {"w", "x", "y", "z"};
    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    public NetFile {
        network = network.foldGains();
        if (network.topology().inputCount() != 4 || network.topology().outputCount() != 4) {
            throw new IllegalArgumentException("evojoint nets have 4 inputs and 4 outputs");
        }
        provenance = provenance == null ? F.objectNode() : provenance.deepCopy();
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
        root.put("version", VERSION);
        ArrayNode nodes = root.putArray("nodes");
        for (int j = 0; j < t.nodeCount(); j++) {
            ObjectNode n = nodes.addObject();
            n.put("id", t.nodeId(j));
            n.put("role", t.role(j).label());
            if (j < t.inputCount()) {
                n.put("name", COMPONENTS[j]);
                continue;
            }
            if (t.role(j) == NodeRole.OUTPUT) {
                n.put("name", COMPONENTS[j - (t.nodeCount() - t.outputCount())]);
            }
            n.put("activation", t.activation(j).label());
            n.put("bias", network.bias(j));
        }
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
        io.set("limbAxis", ConfigWriter.direction(limbAxis));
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
            return parse(root);
        } catch (IllegalArgumentException e) { // ConfigException included
            throw new InputFileException(source, e.getMessage());
        }
    }

    private static NetFile parse(JsonNode root) {
        if (!root.isObject()) {
            throw new IllegalArgumentException("a net file is a JSON object");
        }
        String format = root.path("format").asText(null);
        if (!FORMAT.equals(format)) {
            throw new IllegalArgumentException("not an evojoint net file (\"format\" is "
                    + (format == null ? "missing" : "\"" + format + "\"") + ", expected \"" + FORMAT + "\")");
        }
        JsonNode version = root.get("version");
        if (version == null || !version.isIntegralNumber()) {
            throw new IllegalArgumentException("\"version\" must be an integer");
        }
        if (version.asInt() != VERSION) {
            throw new IllegalArgumentException("net format version " + version.asText() + " is not supported (this"
                    + " evojoint reads version " + VERSION + ")");
        }
        JsonNode nodes = root.get("nodes"), links = root.get("links");
        if (nodes == null || !nodes.isArray()) {
            throw new IllegalArgumentException("\"nodes\" must be an array");
        }
        if (links == null || !links.isArray()) {
            throw new IllegalArgumentException("\"links\" must be an array");
        }
        // node order in the file, validated; then the internal order: inputs, hidden, outputs
        int n = nodes.size();
        Map<Integer, Integer> position = new HashMap<>();
        NodeRole[] role = new NodeRole[n];
        Activation[] act = new Activation[n];
        double[] bias = new double[n];
        int[] id = new int[n];
        List<Integer> in = new ArrayList<>(), hid = new ArrayList<>(), out = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            JsonNode node = nodes.get(i);
            String where = "nodes[" + i + "]";
            if (!node.isObject()) {
                throw new IllegalArgumentException(where + " must be an object");
            }
            JsonNode idNode = node.get("id");
            if (idNode == null || !idNode.canConvertToInt() || !idNode.isIntegralNumber()) {
                throw new IllegalArgumentException(where + ".id must be an integer");
            }
            id[i] = idNode.asInt();
            if (position.put(id[i], i) != null) {
                throw new IllegalArgumentException(where + ": node id " + id[i] + " is used twice");
            }
            role[i] = NodeRole.fromLabel(node.path("role").asText(""));
            if (role[i] == null) {
                throw new IllegalArgumentException(where + ".role must be input, hidden or output");
            }
            if (role[i] != NodeRole.INPUT) {
                act[i] = Activation.fromLabel(node.path("activation").asText(""));
                if (act[i] == null) {
                    throw new IllegalArgumentException(where + ".activation must be logistic, tanh or identity");
                }
                bias[i] = finite(node.get("bias"), where + ".bias");
            }
            (role[i] == NodeRole.INPUT ? in : role[i] == NodeRole.HIDDEN ? hid : out).add(i);
        }
        if (in.size() != 4 || out.size() != 4) {
            throw new IllegalArgumentException("a net needs 4 input and 4 output nodes, got " + in.size() + " and "
                    + out.size());
        }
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
            JsonNode link = links.get(l);
            String where = "links[" + l + "]";
            if (!link.isObject()) {
                throw new IllegalArgumentException(where + " must be an object");
            }
            int f = nodeRef(link.get("from"), position, where + ".from");
            int t = nodeRef(link.get("to"), position, where + ".to");
            if (f >= t) {
                throw new IllegalArgumentException(where + ": node " + id[f] + " -> " + id[t]
                        + " does not go from an earlier node to a later one");
            }
            if (role[t] == NodeRole.INPUT) {
                throw new IllegalArgumentException(where + ": input node " + id[t] + " cannot receive a link");
            }
            if (role[f] == NodeRole.OUTPUT && role[t] != NodeRole.OUTPUT) {
                throw new IllegalArgumentException(where + ": output node " + id[f] + " feeds a hidden node,"
                        + " which evojoint nets do not allow (outputs may feed only later outputs)");
            }
            if (!seen.add(((long) f << 32) | t)) {
                throw new IllegalArgumentException(where + ": link " + id[f] + " -> " + id[t] + " appears twice");
            }
            from[l] = internal[f];
            to[l] = internal[t];
            weight[l] = finite(link.get("weight"), where + ".weight");
        }
        Activation[] iAct = new Activation[n];
        int[] iId = new int[n];
        for (int k = 0; k < n; k++) {
            iAct[k] = act[order.get(k)];
            iId[k] = id[order.get(k)];
        }
        Topology top = new Topology(4, 4, iAct, null, iId, from, to);
        double[] params = new double[top.parameterCount()];
        for (int l = 0; l < m; l++) {
            params[top.linkIndex(from[l], to[l])] = weight[l];
        }
        for (int k = 4; k < n; k++) {
            params[top.biasIndex(k)] = bias[order.get(k)];
        }
        JsonNode io = root.get("io");
        if (io == null || !io.isObject()) {
            throw new IllegalArgumentException("\"io\" must be an object");
        }
        TargetKind target = TargetKind.fromLabel(io.path("target").asText(""));
        if (target == null) {
            throw new IllegalArgumentException("io.target must be \"correction\" or \"corrected\"");
        }
        JsonNode embedded = F.objectNode().set("limb", F.objectNode().set("axis", io.get("limbAxis")));
        if (io.get("limbAxis") == null) {
            throw new IllegalArgumentException("io.limbAxis is required");
        }
        ((ObjectNode) embedded).set("constraint", root.get("constraint"));
        if (root.get("constraint") == null) {
            throw new IllegalArgumentException("\"constraint\" is required");
        }
        var rc = ConfigReader.fromJson(embedded);
        JsonNode prov = root.get("provenance");
        if (prov != null && !prov.isObject()) {
            throw new IllegalArgumentException("\"provenance\" must be an object");
        }
        return new NetFile(Network.of(top, params), target, rc.limbAxis(), rc.constraint(),
                prov == null ? null : (ObjectNode) prov);
    }

    private static int nodeRef(JsonNode v, Map<Integer, Integer> position, String where) {
        if (v == null || !v.isIntegralNumber() || !v.canConvertToInt()) {
            throw new IllegalArgumentException(where + " must be a node id");
        }
        Integer p = position.get(v.asInt());
        if (p == null) {
            throw new IllegalArgumentException(where + ": there is no node " + v.asInt());
        }
        return p;
    }

    private static double finite(JsonNode v, String where) {
        if (v == null || !v.isNumber() || !Double.isFinite(v.asDouble())) {
            throw new IllegalArgumentException(where + " must be a finite number");
        }
        return v.asDouble();
    }
}
