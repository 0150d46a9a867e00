package org.evojoint.network;

import java.util.Arrays;

/**
 * A network: a {@link Topology} and its parameter vector (link weights, then biases). Immutable; the
 * evaluators it hands out are per-thread.
 */
public final class Network {

    private final Topology topology;
    private final double[] params;

    private Network(Topology topology, double[] params) {
        this.topology = topology;
        this.params = params;
    }

    /** A network with a copy of {@code params} (length {@link Topology#parameterCount()}, all finite). */
    public static Network of(Topology topology, double[] params) {
        if (params.length != topology.parameterCount()) {
            throw new IllegalArgumentException("the topology has " + topology.parameterCount() + " parameters, got "
                    + params.length);
        }
        for (double p : params) {
            if (!Double.isFinite(p)) {
                throw new IllegalArgumentException("network parameters must be finite, got " + p);
            }
        }
        return new Network(topology, params.clone());
    }

    public Topology topology() {
        return topology;
    }

    /** A copy of the parameter vector. */
    public double[] parameters() {
        return params.clone();
    }

    public double weight(int link) {
        return params[link];
    }

    public double bias(int node) {
        return params[topology.biasIndex(node)];
    }

    /**
     * The same function with every gain folded into the node's weights and bias ({@code f(g(b + sum w x)) =
     * f(gb + sum gw x)}), so that the result has gain 1 everywhere: the form written to net files. Outputs agree
     * with this network's to rounding (about 1e-16 relative), and exactly when all gains are 1.
     */
    public Network foldGains() {
        if (!topology.hasGains()) {
            return this;
        }
        double[] p = params.clone();
        for (int l = 0; l < topology.linkCount(); l++) {
            p[l] *= topology.gain(topology.to(l));
        }
        int n = topology.nodeCount();
        Activation[] act = new Activation[n];
        int[] ids = new int[n];
        for (int j = 0; j < n; j++) {
            act[j] = topology.activation(j);
            ids[j] = topology.nodeId(j);
            if (j >= topology.inputCount()) {
                p[topology.biasIndex(j)] *= topology.gain(j);
            }
        }
        int[] from = new int[topology.linkCount()], to = new int[topology.linkCount()];
        for (int l = 0; l < from.length; l++) {
            from[l] = topology.from(l);
            to[l] = topology.to(l);
        }
        Topology t = new Topology(topology.inputCount(), topology.outputCount(), act, null, ids, from, to);
        return new Network(t, p);
    }

    /** Outputs for {@code n} inputs {@code in[c][i]} into {@code out[k][i]}, with a fresh batch kernel. */
    public void forward(double[][] in, int n, double[][] out) {
        new BatchKernel(topology).forward(params, in, n, out);
    }

    /** Outputs for all inputs, component-major ({@code [output][pattern]}). */
    public double[][] forward(double[][] in, int n) {
        double[][] out = new double[topology.outputCount()][n];
        forward(in, n, out);
        return out;
    }

    /** A new allocation-free single-query evaluator (one per thread). */
    public QueryEvaluator newQuery() {
        return new QueryEvaluator(topology, params);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Network && ((Network) o).topology.equals(topology) && Arrays.equals(((Network) o).params, params);
    }

    @Override
    public int hashCode() {
        return topology.hashCode() * 31 + Arrays.hashCode(params);
    }
}
