package org.evojoint.netfile;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;

/**
 * Random evojoint networks for the net-file tests: any feed-forward graph over 4 inputs, some hidden nodes and 4
 * outputs (skip links, hidden-to-hidden and output-to-output links), all three activations, non-unit gains, and
 * node ids that are not positions. Seeded {@link SplittableRandom}, independent of the project's generator.
 */
final class RandomNets {

    private RandomNets() {
    }

    /**
     * @param hidden  number of hidden nodes
     * @param density probability of each possible link
     * @param scale   weights and biases are uniform in [-scale, scale]; large scales drive activations into their
     *                clamps
     * @param gains   whether some nodes get a gain other than 1
     */
    static Network network(SplittableRandom rnd, int hidden, double density, double scale, boolean gains) {
        int n = 4 + hidden + 4;
        Activation[] act = new Activation[n];
        double[] gain = new double[n];
        for (int j = 0; j < n; j++) {
            act[j] = j < 4 ? null : Activation.values()[rnd.nextInt(3)];
            gain[j] = gains && j >= 4 && rnd.nextBoolean() ? rnd.nextDouble(0.25, 3) : 1;
        }
        List<Integer> ids = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            ids.add(100 + 7 * j);
        }
        Collections.shuffle(ids, new java.util.Random(rnd.nextLong()));
        int[] id = ids.stream().mapToInt(Integer::intValue).toArray();
        List<int[]> links = new ArrayList<>();
        for (int t = 4; t < n; t++) {
            for (int f = 0; f < t; f++) {
                if (rnd.nextDouble() < density) {
                    links.add(new int[] {f, t});
                }
            }
        }
        int[] from = links.stream().mapToInt(l -> l[0]).toArray(), to = links.stream().mapToInt(l -> l[1]).toArray();
        Topology top = new Topology(4, 4, act, gain, id, from, to);
        double[] p = new double[top.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = rnd.nextDouble(-scale, scale);
        }
        return Network.of(top, p);
    }

    /** A net with every kind of link and activation, whatever the random draws. */
    static Network everyFeature(SplittableRandom rnd) {
        while (true) {
            Network net = network(rnd, 4, 0.6, 2, true);
            if (hasEveryFeature(net.topology())) {
                return net;
            }
        }
    }

    static boolean hasEveryFeature(Topology t) {
        boolean skip = false, hiddenToHidden = false, outputToOutput = false, gain = false;
        boolean[] act = new boolean[3];
        int firstOutput = t.nodeCount() - 4;
        for (int l = 0; l < t.linkCount(); l++) {
            int f = t.from(l), to = t.to(l);
            skip |= f < 4 && to >= firstOutput;
            hiddenToHidden |= f >= 4 && f < firstOutput && to < firstOutput;
            outputToOutput |= f >= firstOutput;
        }
        for (int j = 4; j < t.nodeCount(); j++) {
            act[t.activation(j).ordinal()] = true;
            gain |= t.gain(j) != 1;
        }
        return skip && hiddenToHidden && outputToOutput && gain && act[0] && act[1] && act[2];
    }

    /** Unit quaternions, component-major {@code [c][i]}. */
    static double[][] inputs(SplittableRandom rnd, int n) {
        double[][] in = new double[4][n];
        for (int i = 0; i < n; i++) {
            double[] q = Sampling.rotation(rnd).toArray();
            for (int c = 0; c < 4; c++) {
                in[c][i] = q[c];
            }
        }
        return in;
    }

    static NetFile file(Network net, SplittableRandom rnd) {
        ConstraintConfig c = rnd.nextBoolean() ? new ConstraintConfig.Cone(Vec3.Y, 20)
                : new ConstraintConfig.Polygon(Vec3.Y, List.of(new Vec3(0.5, 1, 0.5), new Vec3(-0.5, 1, 0.5),
                        new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5)));
        Vec3 axis = rnd.nextBoolean() ? Vec3.Y : Sampling.unitVector(rnd);
        if (c instanceof ConstraintConfig.Cone && axis != Vec3.Y) {
            c = new ConstraintConfig.Cone(axis, 30);
        }
        ObjectNode prov = com.fasterxml.jackson.databind.node.JsonNodeFactory.instance.objectNode();
        prov.put("createdBy", "RandomNets");
        long seed = rnd.nextLong();
        prov.put("seed", seed);
        prov.put("fitness", rnd.nextDouble());
        TargetKind target = rnd.nextBoolean() ? TargetKind.CORRECTION : TargetKind.CORRECTED;
        // from a draw already made, so that the other nets these streams give stay as they were
        TargetHemisphere sheet = (seed & 1) == 0 ? TargetHemisphere.INPUT : TargetHemisphere.CANONICAL;
        return new NetFile(net, target, sheet, InputMode.values()[rnd.nextInt(InputMode.values().length)], axis, c,
                prov);
    }

    /**
     * The same document with its nodes in another topological order: each input moved to a random place before
     * its first consumer (so inputs interleave with hidden nodes) while hidden nodes and outputs keep their order.
     * The evaluation order (inputs, hidden, outputs, each in file order) is unchanged, so outputs stay bit for bit.
     */
    static ObjectNode interleaveInputs(ObjectNode doc, SplittableRandom rnd) {
        ObjectNode copy = doc.deepCopy();
        ArrayNode nodes = (ArrayNode) copy.get("nodes");
        List<ObjectNode> inputs = new ArrayList<>(), rest = new ArrayList<>();
        nodes.forEach(n -> (n.get("role").asText().equals("input") ? inputs : rest).add((ObjectNode) n));
        List<ObjectNode> order = new ArrayList<>(rest);
        for (int k = inputs.size() - 1; k >= 0; k--) { // back to front keeps w, x, y, z in order
            ObjectNode in = inputs.get(k);
            int limit = firstConsumer(copy, order, in.get("id").asInt());
            if (k < inputs.size() - 1) {
                limit = Math.min(limit, order.indexOf(inputs.get(k + 1)));
            }
            order.add(rnd.nextInt(limit + 1), in);
        }
        nodes.removeAll();
        order.forEach(nodes::add);
        return copy;
    }

    /** The place in {@code order} of the first node that {@code id} feeds, or the end. */
    private static int firstConsumer(ObjectNode doc, List<ObjectNode> order, int id) {
        int first = order.size();
        for (var link : doc.get("links")) {
            if (link.get("from").asInt() == id) {
                for (int i = 0; i < order.size(); i++) {
                    if (order.get(i).get("id").asInt() == link.get("to").asInt()) {
                        first = Math.min(first, i);
                    }
                }
            }
        }
        return first;
    }

    /**
     * The same document with its nodes in a random topological order, inputs kept in their order among
     * themselves and outputs among themselves (their order is their meaning). Hidden nodes may change places, and
     * with them the evaluation order: the outputs then agree with the original to rounding, not bit for bit.
     */
    static ObjectNode anyTopologicalOrder(ObjectNode doc, SplittableRandom rnd) {
        ObjectNode copy = doc.deepCopy();
        ArrayNode nodes = (ArrayNode) copy.get("nodes");
        List<ObjectNode> todo = new ArrayList<>(), order = new ArrayList<>();
        nodes.forEach(n -> todo.add((ObjectNode) n));
        java.util.Set<Integer> placed = new java.util.HashSet<>();
        while (!todo.isEmpty()) {
            List<ObjectNode> ready = new ArrayList<>();
            for (ObjectNode n : todo) {
                if (ready(copy, todo, n, placed)) {
                    ready.add(n);
                }
            }
            ObjectNode next = ready.get(rnd.nextInt(ready.size()));
            todo.remove(next);
            order.add(next);
            placed.add(next.get("id").asInt());
        }
        nodes.removeAll();
        order.forEach(nodes::add);
        return copy;
    }

    /** Whether all of {@code n}'s sources are placed and no earlier node of its role (input or output) is waiting. */
    private static boolean ready(ObjectNode doc, List<ObjectNode> todo, ObjectNode n, java.util.Set<Integer> placed) {
        int id = n.get("id").asInt();
        for (var link : doc.get("links")) {
            if (link.get("to").asInt() == id && !placed.contains(link.get("from").asInt())) {
                return false;
            }
        }
        String role = n.get("role").asText();
        return role.equals("hidden") || todo.stream().filter(m -> m.get("role").asText().equals(role))
                .findFirst().orElseThrow() == n;
    }

    /** The same document with its links in a random order. */
    static ObjectNode shuffleLinks(ObjectNode doc, SplittableRandom rnd) {
        ObjectNode copy = doc.deepCopy();
        ArrayNode links = (ArrayNode) copy.get("links");
        List<ObjectNode> l = new ArrayList<>();
        links.forEach(x -> l.add((ObjectNode) x));
        Collections.shuffle(l, new java.util.Random(rnd.nextLong()));
        links.removeAll();
        l.forEach(links::add);
        return copy;
    }
}
