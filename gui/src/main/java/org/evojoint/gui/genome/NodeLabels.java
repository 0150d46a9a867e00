package org.evojoint.gui.genome;

import org.evojoint.network.Activation;

/**
 * The names the grid and the graph give nodes: inputs and outputs by their quaternion component ({@code iw} ..
 * {@code iz}, {@code ow} .. {@code oz}), hidden nodes {@code h1 .. hH} by their place in the genome, so that a
 * hidden node keeps its name in both views and across generations.
 */
public final class NodeLabels {

    private static final String COMPONENTS = "wxyz";

    private NodeLabels() {
    }

    /** The name of genome node {@code node} of a genome with {@code inputs} inputs and {@code nodes} nodes. */
    public static String of(int node, int inputs, int outputs, int nodes) {
        if (node < 0 || node >= nodes) {
            throw new IllegalArgumentException("node " + node + " of " + nodes);
        }
        if (node < inputs) {
            return "i" + component(node, inputs);
        }
        if (node >= nodes - outputs) {
            return "o" + component(node - (nodes - outputs), outputs);
        }
        return "h" + (node - inputs + 1);
    }

    private static String component(int k, int count) {
        return count == 4 ? String.valueOf(COMPONENTS.charAt(k)) : String.valueOf(k + 1);
    }

    /**
     * The activation index shown on the diagonal: 0 for a node that is not expressed, otherwise 1 + the
     * function's place among evojoint's templates (1 logistic, 2 tanh, 3 identity), whatever the run's template
     * list, so that an index means the same function in every run.
     */
    public static int activationIndex(Activation a) {
        return a == null ? 0 : a.ordinal() + 1;
    }

    /** "1 logistic, 2 tanh, 3 identity": the legend of {@link #activationIndex}. */
    public static String activationLegend() {
        StringBuilder sb = new StringBuilder("0 not expressed");
        for (Activation a : Activation.values()) {
            sb.append(", ").append(activationIndex(a)).append(' ').append(a.label());
        }
        return sb.toString();
    }
}
