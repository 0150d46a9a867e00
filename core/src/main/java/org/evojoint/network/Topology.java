package org.evojoint.network;

import java.util.Arrays;

/**
 * The structure of a feed-forward network (a GMLP): nodes in a topological order, and links, each from an
 * earlier node to a later one. Skip links and links between hidden nodes are allowed; so are links between
 * output nodes. Every non-input node has a bias.
 *
 * <p>Nodes {@code 0 .. inputs-1} are the inputs, the last {@code outputs} nodes are the outputs, the hidden
 * nodes are in between. Links are kept sorted by target node, then source node, so each node's incoming links
 * are contiguous ({@link #inStart(int)}).
 *
 * <p><b>Parameter vector.</b> Weights and biases live outside the topology, in one {@code double[]} of length
 * {@link #parameterCount()}: first the link weights in link order, then the biases of the non-input nodes in
 * node order ({@link #biasIndex(int)}).
 *
 * <p>Immutable.
 */
public final class Topology {

    private final int inputs, outputs, nodes;
    private final Activation[] activation;
    private final double[] gain;
    private final int[] nodeId;
    private final int[] from, to;
    private final int[] inStart;

    /**
     * @param inputs     number of input nodes
     * @param outputs    number of output nodes
     * @param activation per node (entries for inputs are ignored and may be null)
     * @param gain       per node; null means 1 everywhere
     * @param nodeId     per node, a stable identifier (the genome's node index); null means 0, 1, 2, ...
     * @param from       link sources
     * @param to         link targets; every link must satisfy {@code from < to}, {@code to >= inputs}
     */
    public Topology(int inputs, int outputs, Activation[] activation, double[] gain, int[] nodeId,
                    int[] from, int[] to) {
        int n = activation.length;
        if (inputs < 1 || outputs < 1 || inputs + outputs > n) {
            throw new IllegalArgumentException("bad node counts: " + inputs + " inputs, " + outputs + " outputs, "
                    + n + " nodes");
        }
        if (from.length != to.length) {
            throw new IllegalArgumentException("link arrays differ in length");
        }
        this.inputs = inputs;
        this.outputs = outputs;
        this.nodes = n;
        this.activation = activation.clone();
        for (int i = 0; i < inputs; i++) {
            this.activation[i] = null;
        }
        for (int i = inputs; i < n; i++) {
            if (this.activation[i] == null) {
                throw new IllegalArgumentException("node " + i + " has no activation function");
            }
        }
        this.gain = gain == null ? filled(n, 1.0) : gain.clone();
        if (this.gain.length != n) {
            throw new IllegalArgumentException("one gain per node is needed");
        }
        this.nodeId = nodeId == null ? identity(n) : nodeId.clone();
        Integer[] order = new Integer[from.length];
        for (int l = 0; l < from.length; l++) {
            order[l] = l;
            if (!(from[l] >= 0 && from[l] < to[l] && to[l] < n && to[l] >= inputs)) {
                throw new IllegalArgumentException("link " + from[l] + " -> " + to[l]
                        + " does not go forward to a non-input node");
            }
        }
        Arrays.sort(order, (a, b) -> to[a] != to[b] ? Integer.compare(to[a], to[b]) : Integer.compare(from[a], from[b]));
        this.from = new int[from.length];
        this.to = new int[from.length];
        for (int l = 0; l < order.length; l++) {
            this.from[l] = from[order[l]];
            this.to[l] = to[order[l]];
            if (l > 0 && this.from[l] == this.from[l - 1] && this.to[l] == this.to[l - 1]) {
                throw new IllegalArgumentException("duplicate link " + this.from[l] + " -> " + this.to[l]);
            }
        }
        inStart = new int[n + 1];
        for (int l = 0; l < this.to.length; l++) {
            inStart[this.to[l] + 1]++;
        }
        for (int i = 0; i < n; i++) {
            inStart[i + 1] += inStart[i];
        }
    }

    /**
     * A fully connected layered network: every input to every hidden node, every hidden node to every output
     * (or inputs straight to outputs when {@code hidden == 0}).
     */
    public static Topology layered(int inputs, int hidden, int outputs, Activation hiddenAct, Activation outputAct) {
        int n = inputs + hidden + outputs;
        Activation[] act = new Activation[n];
        for (int i = inputs; i < n; i++) {
            act[i] = i < inputs + hidden ? hiddenAct : outputAct;
        }
        int links = hidden == 0 ? inputs * outputs : inputs * hidden + hidden * outputs;
        int[] f = new int[links], t = new int[links];
        int l = 0;
        if (hidden == 0) {
            for (int o = 0; o < outputs; o++) {
                for (int i = 0; i < inputs; i++) {
                    f[l] = i;
                    t[l++] = inputs + o;
                }
            }
        } else {
            for (int h = 0; h < hidden; h++) {
                for (int i = 0; i < inputs; i++) {
                    f[l] = i;
                    t[l++] = inputs + h;
                }
            }
            for (int o = 0; o < outputs; o++) {
                for (int h = 0; h < hidden; h++) {
                    f[l] = inputs + h;
                    t[l++] = inputs + hidden + o;
                }
            }
        }
        return new Topology(inputs, outputs, act, null, null, f, t);
    }

    /**
     * The complete GMLP: every forward link among {@code inputs + hidden + outputs} nodes (skip links, links
     * between hidden nodes and between outputs included), the network a fully set Miller-matrix genome expresses.
     */
    public static Topology complete(int inputs, int hidden, int outputs, Activation hiddenAct, Activation outputAct) {
        int n = inputs + hidden + outputs;
        Activation[] act = new Activation[n];
        int links = 0;
        for (int j = inputs; j < n; j++) {
            act[j] = j < inputs + hidden ? hiddenAct : outputAct;
            links += j;
        }
        int[] f = new int[links], t = new int[links];
        int l = 0;
        for (int j = inputs; j < n; j++) {
            for (int i = 0; i < j; i++) {
                f[l] = i;
                t[l++] = j;
            }
        }
        return new Topology(inputs, outputs, act, null, null, f, t);
    }

    public int inputCount() {
        return inputs;
    }

    public int outputCount() {
        return outputs;
    }

    public int nodeCount() {
        return nodes;
    }

    public int hiddenCount() {
        return nodes - inputs - outputs;
    }

    public int linkCount() {
        return from.length;
    }

    /** Weights plus biases. */
    public int parameterCount() {
        return from.length + nodes - inputs;
    }

    public int biasIndex(int node) {
        if (node < inputs) {
            throw new IllegalArgumentException("input node " + node + " has no bias");
        }
        return from.length + node - inputs;
    }

    public NodeRole role(int node) {
        return node < inputs ? NodeRole.INPUT : node >= nodes - outputs ? NodeRole.OUTPUT : NodeRole.HIDDEN;
    }

    /** Null for inputs. */
    public Activation activation(int node) {
        return activation[node];
    }

    public double gain(int node) {
        return gain[node];
    }

    public int nodeId(int node) {
        return nodeId[node];
    }

    public int from(int link) {
        return from[link];
    }

    public int to(int link) {
        return to[link];
    }

    /** Node {@code j}'s incoming links are {@code inStart(j) .. inStart(j + 1) - 1}. */
    public int inStart(int node) {
        return inStart[node];
    }

    /** The link index of {@code from -> to}, or -1. */
    public int linkIndex(int source, int target) {
        for (int l = inStart[target]; l < inStart[target + 1]; l++) {
            if (from[l] == source) {
                return l;
            }
        }
        return -1;
    }

    /** Whether any gain differs from 1. */
    public boolean hasGains() {
        for (double g : gain) {
            if (g != 1) {
                return true;
            }
        }
        return false;
    }

    private static double[] filled(int n, double v) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    private static int[] identity(int n) {
        int[] a = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        return a;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Topology)) {
            return false;
        }
        Topology t = (Topology) o;
        return inputs == t.inputs && outputs == t.outputs && Arrays.equals(activation, t.activation)
                && Arrays.equals(gain, t.gain) && Arrays.equals(nodeId, t.nodeId) && Arrays.equals(from, t.from)
                && Arrays.equals(to, t.to);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(from) * 31 + Arrays.hashCode(to);
    }

    @Override
    public String toString() {
        return "Topology(" + inputs + " inputs, " + hiddenCount() + " hidden, " + outputs + " outputs, "
                + linkCount() + " links)";
    }
}
