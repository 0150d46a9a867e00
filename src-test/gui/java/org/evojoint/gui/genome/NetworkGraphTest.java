package org.evojoint.gui.genome;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.NodeRole;
import org.evojoint.network.Topology;
import org.junit.jupiter.api.Test;

/** The graph's layout (depth, columns, positions) and link strengths on a hand-built network. */
class NetworkGraphTest {

    /*
     * inputs 0-3; hidden 4 (genome node 7: h4) fed by iw, hidden 5 (genome node 9: h6) fed by h4 and ix;
     * outputs 6 (from h6), 7 (from iw), 8 (from h4), 9 (from output 8).
     */
    private static final int[] FROM = {0, 4, 1, 5, 0, 4, 8};
    private static final int[] TO = {4, 5, 5, 6, 7, 8, 9};
    private static final double[] WEIGHTS = {0.5, -2, 1, 0.25, -0.5, 1.5, 0.1};

    private static Network network(double[] gain) {
        Activation[] act = new Activation[10];
        for (int j = 4; j < 10; j++) {
            act[j] = j < 6 ? Activation.TANH : Activation.IDENTITY;
        }
        int[] ids = {0, 1, 2, 3, 7, 9, 12, 13, 14, 15};
        Topology t = new Topology(4, 4, act, gain, ids, FROM, TO);
        double[] p = new double[t.parameterCount()];
        for (int l = 0; l < FROM.length; l++) {
            p[t.linkIndex(FROM[l], TO[l])] = WEIGHTS[l];
        }
        p[t.biasIndex(5)] = 0.75;
        return Network.of(t, p);
    }

    private final NetworkGraph graph = NetworkGraph.of(network(null));

    @Test
    void depthIsTheLongestPathFromAnInputAndOutputsShareTheLastColumn() {
        assertThat(graph.nodes()).extracting(NetworkGraph.GraphNode::depth).containsExactly(0, 0, 0, 0, 1, 2, 3, 1, 2, 3);
        assertThat(graph.columns()).isEqualTo(4);
        assertThat(graph.nodes()).extracting(NetworkGraph.GraphNode::column).containsExactly(0, 0, 0, 0, 1, 2, 3, 3, 3, 3);
        assertThat(graph.nodes()).extracting(NetworkGraph.GraphNode::x)
                .containsExactly(0.0, 0.0, 0.0, 0.0, 1 / 3.0, 2 / 3.0, 1.0, 1.0, 1.0, 1.0);
        // four nodes in a column at 1/5 .. 4/5; a hidden node alone in its column a quarter slot off the middle,
        // down in odd columns and up in even ones
        assertThat(graph.nodes().get(0).y()).isCloseTo(0.2, within(1e-12));
        assertThat(graph.nodes().get(3).y()).isCloseTo(0.8, within(1e-12));
        assertThat(graph.nodes().get(4).y()).isCloseTo(0.625, within(1e-12));
        assertThat(graph.nodes().get(5).y()).isCloseTo(0.375, within(1e-12));
        assertThat(graph.nodes().get(9).y()).isCloseTo(0.8, within(1e-12));
    }

    @Test
    void nodesAreNamedAsOnTheGridWithTheirFunctionAndBias() {
        assertThat(graph.nodes()).extracting(NetworkGraph.GraphNode::label)
                .containsExactly("iw", "ix", "iy", "iz", "h4", "h6", "ow", "ox", "oy", "oz");
        NetworkGraph.GraphNode h6 = graph.nodes().get(5);
        assertThat(h6.role()).isEqualTo(NodeRole.HIDDEN);
        assertThat(h6.activation()).isEqualTo(Activation.TANH);
        assertThat(h6.bias()).isEqualTo(0.75);
        assertThat(graph.nodes().get(0).activation()).isNull();
        assertThat(graph.describe(5)).isEqualTo("h6: hidden tanh, depth 2, bias +0.7500, from ix +1.0000, h4 -2.0000");
        assertThat(graph.describe(1)).isEqualTo("ix: input x");
    }

    @Test
    void strengthIsTheWeightOverTheLargestAndDrawingGoesWeakToStrong() {
        assertThat(graph.maxAbsWeight()).isEqualTo(2);
        assertThat(graph.weightScale()).as("the 7th of 7").isEqualTo(2);
        NetworkGraph.GraphLink h4h6 = graph.links().stream().filter(l -> l.from() == 4 && l.to() == 5).findFirst()
                .orElseThrow();
        assertThat(h4h6.weight()).isEqualTo(-2);
        assertThat(h4h6.strength()).isEqualTo(1);
        assertThat(graph.links()).hasSize(7);
        assertThat(graph.linksByStrength().get(0).weight()).isEqualTo(0.1);
        assertThat(graph.linksByStrength().get(6)).isEqualTo(h4h6);
        assertThat(graph.summary()).isEqualTo("2 hidden nodes in 2 layers, 7 links, weights -2.000 to +1.500");
    }

    @Test
    void oneHugeWeightDoesNotFadeTheOthers() {
        // ten links of weight 1 .. 9 and one of 1000: the scale is the 90th percentile, 9
        Activation[] act = new Activation[8];
        java.util.Arrays.fill(act, 4, 8, Activation.IDENTITY);
        int[] from = new int[10], to = new int[10];
        for (int l = 0; l < 10; l++) {
            from[l] = l % 4;
            to[l] = 4 + l / 4 + (l >= 8 ? 1 : 0);
        }
        Topology t = new Topology(4, 4, act, null, null, from, to);
        double[] p = new double[t.parameterCount()];
        for (int l = 0; l < 10; l++) {
            p[l] = l < 9 ? l + 1 : -1000;
        }

        NetworkGraph g = NetworkGraph.of(Network.of(t, p));

        assertThat(g.maxAbsWeight()).isEqualTo(1000);
        assertThat(g.weightScale()).isEqualTo(9);
        assertThat(g.links()).extracting(NetworkGraph.GraphLink::strength)
                .containsExactly(1 / 9.0, 2 / 9.0, 3 / 9.0, 4 / 9.0, 5 / 9.0, 6 / 9.0, 7 / 9.0, 8 / 9.0, 1.0, 1.0);
    }

    @Test
    void gainsAreFoldedIntoTheWeightsAsInANetFile() {
        double[] gain = {1, 1, 1, 1, 2, 1, 1, 1, 1, 1};

        NetworkGraph folded = NetworkGraph.of(network(gain));

        NetworkGraph.GraphLink iwh4 = folded.links().stream().filter(l -> l.to() == 4).findFirst().orElseThrow();
        assertThat(iwh4.weight()).isEqualTo(1.0);
    }

    @Test
    void aNetworkWithoutHiddenNodesHasTwoColumns() {
        Topology t = Topology.layered(4, 0, 4, Activation.TANH, Activation.IDENTITY);
        NetworkGraph g = NetworkGraph.of(Network.of(t, new double[t.parameterCount()]));

        assertThat(g.columns()).isEqualTo(2);
        assertThat(g.nodes().get(4).x()).isEqualTo(1.0);
        assertThat(g.maxAbsWeight()).isZero();
        assertThat(g.links()).allSatisfy(l -> assertThat(l.strength()).isZero());
    }
}
