package org.evojoint.gui.genome;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;

import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.NodeRole;
import org.evojoint.network.Topology;

/**
 * Where the network graph draws a network: inputs in the left column, hidden nodes in columns by depth (the
 * longest path from an input, which the feed-forward order makes a single pass), outputs in the right column;
 * positions in the unit square, each column's nodes spread evenly in node order. Links carry the weights as a net
 * file holds them (gains folded) and their strength, {@code |weight|} over the 90th percentile of {@code |weight|},
 * capped at 1: one huge weight (evolved nets have some in the thousands) would otherwise fade every other link.
 * Immutable.
 */
public final class NetworkGraph {

    /**
     * A node placed in the graph.
     *
     * @param node       its index in the topology
     * @param label      its name ({@link NodeLabels}: {@code iw}, {@code h3}, {@code oz})
     * @param role       input, hidden or output
     * @param activation its function; null for inputs
     * @param bias       its bias; 0 for inputs
     * @param depth      0 for inputs, else 1 + the largest depth among its sources (1 without sources)
     * @param column     0 for inputs, the depth for hidden nodes, one past the deepest hidden node for outputs
     * @param x          horizontal position in [0, 1], by column
     * @param y          vertical position in (0, 1), by place in its column (hidden columns shifted alternately
 *                   up and down by a quarter of their spacing)
     */
    public record GraphNode(int node, String label, NodeRole role, Activation activation, double bias, int depth,
                            int column, double x, double y) {
    }

    /**
     * A link of the graph.
     *
     * @param from     source node index
     * @param to       target node index
     * @param weight   its weight (gains folded)
     * @param strength {@code |weight|} over the {@link #weightScale() weight scale}, at most 1 (0 when every weight
 *                 is 0)
     */
    public record GraphLink(int from, int to, double weight, double strength) {
    }

    private final List<GraphNode> nodes;
    private final List<GraphLink> links;
    private final int columns;
    private final double maxAbsWeight, weightScale;

    private NetworkGraph(List<GraphNode> nodes, List<GraphLink> links, int columns, double maxAbsWeight,
                         double weightScale) {
        this.nodes = List.copyOf(nodes);
        this.links = List.copyOf(links);
        this.columns = columns;
        this.maxAbsWeight = maxAbsWeight;
        this.weightScale = weightScale;
    }

    /** The graph of {@code network}, with its gains folded into the weights as a net file stores them. */
    public static NetworkGraph of(Network network) {
        Network net = network.foldGains();
        Topology t = net.topology();
        int n = t.nodeCount(), in = t.inputCount(), out = t.outputCount();
        int[] depth = new int[n];
        int deepestHidden = 0;
        for (int j = in; j < n; j++) {
            int d = 1;
            for (int l = t.inStart(j); l < t.inStart(j + 1); l++) {
                d = Math.max(d, depth[t.from(l)] + 1);
            }
            depth[j] = d;
            if (t.role(j) == NodeRole.HIDDEN) {
                deepestHidden = Math.max(deepestHidden, d);
            }
        }
        int columns = deepestHidden + 2;
        int[] column = new int[n], count = new int[columns];
        for (int j = 0; j < n; j++) {
            NodeRole r = t.role(j);
            column[j] = r == NodeRole.INPUT ? 0 : r == NodeRole.OUTPUT ? columns - 1 : depth[j];
            count[column[j]]++;
        }
        int[] placed = new int[columns];
        List<GraphNode> nodes = new ArrayList<>(n);
        for (int j = 0; j < n; j++) {
            int c = column[j];
            double x = c / (double) (columns - 1);
            double y = (placed[c]++ + 1) / (double) (count[c] + 1);
            if (c > 0 && c < columns - 1) {
                // hidden columns alternate a quarter slot up and down: in a chain of one-node columns (the GMLP's
                // usual shape) a skip link then does not run straight through the nodes it skips
                y += (c % 2 == 1 ? 0.25 : -0.25) / (count[c] + 1);
            }
            nodes.add(new GraphNode(j, label(t, j), t.role(j), t.activation(j), j < in ? 0 : net.bias(j),
                    j < in ? 0 : depth[j], c, x, y));
        }
        double[] magnitude = new double[t.linkCount()];
        for (int l = 0; l < t.linkCount(); l++) {
            magnitude[l] = Math.abs(net.weight(l));
        }
        Arrays.sort(magnitude);
        double max = magnitude.length == 0 ? 0 : magnitude[magnitude.length - 1];
        double scale = magnitude.length == 0 ? 0 : magnitude[(int) Math.ceil(0.9 * magnitude.length) - 1];
        List<GraphLink> links = new ArrayList<>(t.linkCount());
        for (int l = 0; l < t.linkCount(); l++) {
            double w = net.weight(l);
            links.add(new GraphLink(t.from(l), t.to(l), w, scale > 0 ? Math.min(1, Math.abs(w) / scale) : 0));
        }
        return new NetworkGraph(nodes, links, columns, max, scale);
    }

    /** Hidden nodes are named by their genome node id, inputs and outputs by their component. */
    private static String label(Topology t, int j) {
        int in = t.inputCount();
        return t.role(j) == NodeRole.HIDDEN ? "h" + (t.nodeId(j) - in + 1)
                : NodeLabels.of(j, in, t.outputCount(), t.nodeCount());
    }

    /** Nodes in topology order. */
    public List<GraphNode> nodes() {
        return nodes;
    }

    /** Links in topology order (by target, then source). */
    public List<GraphLink> links() {
        return links;
    }

    /** Links from the weakest to the strongest: the order to draw them in, so that strong links stay visible. */
    public List<GraphLink> linksByStrength() {
        List<GraphLink> sorted = new ArrayList<>(links);
        sorted.sort(Comparator.comparingDouble(GraphLink::strength));
        return sorted;
    }

    /** Columns: inputs, one per hidden depth, outputs. */
    public int columns() {
        return columns;
    }

    /** The largest {@code |weight|}, 0 without links. */
    public double maxAbsWeight() {
        return maxAbsWeight;
    }

    /** The {@code |weight|} of full strength: the 90th percentile of the links' {@code |weight|}, 0 without links. */
    public double weightScale() {
        return weightScale;
    }

    /** One line about node {@code node}: its function, bias and incoming links with their weights. */
    public String describe(int node) {
        GraphNode g = nodes.get(node);
        if (g.role() == NodeRole.INPUT) {
            return g.label() + ": input " + g.label().substring(1);
        }
        StringBuilder sb = new StringBuilder(String.format(Locale.ROOT, "%s: %s %s, depth %d, bias %+.4f", g.label(),
                g.role().label(), g.activation().label(), g.depth(), g.bias()));
        List<String> in = new ArrayList<>();
        for (GraphLink l : links) {
            if (l.to() == node) {
                in.add(String.format(Locale.ROOT, "%s %+.4f", nodes.get(l.from()).label(), l.weight()));
            }
        }
        sb.append(in.isEmpty() ? ", no incoming links" : ", from " + String.join(", ", in));
        return sb.toString();
    }

    /** "3 hidden nodes in 2 layers, 16 links, weights -4.21 to +3.10". */
    public String summary() {
        long hidden = nodes.stream().filter(g -> g.role() == NodeRole.HIDDEN).count();
        double lo = links.stream().mapToDouble(GraphLink::weight).min().orElse(0);
        double hi = links.stream().mapToDouble(GraphLink::weight).max().orElse(0);
        return String.format(Locale.ROOT, "%d hidden node%s in %d layer%s, %d link%s, weights %+.3f to %+.3f", hidden,
                hidden == 1 ? "" : "s", columns - 2, columns == 3 ? "" : "s", links.size(),
                links.size() == 1 ? "" : "s", lo, hi);
    }
}
