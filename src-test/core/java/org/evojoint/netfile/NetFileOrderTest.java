package org.evojoint.netfile;

import org.evojoint.io.Json;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.network.Activation;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.Network;
import org.evojoint.network.NodeRole;
import org.evojoint.network.Topology;
import org.junit.jupiter.api.Test;

/**
 * The evaluation semantics of docs/net-format.md: the two evaluators agree bit for bit; a file may list its nodes
 * in any topological order and its links in any order.
 */
class NetFileOrderTest {

    @Test
    void queryEvaluatorAgreesBitForBitWithTheBatchKernel() {
        SplittableRandom rnd = new SplittableRandom(11);
        // enough nets and patterns for the JIT to compile (and vectorise) the batch kernel's loops
        for (int k = 0; k < 40; k++) {
            Network net = RandomNets.network(rnd, rnd.nextInt(10), rnd.nextDouble(0.2, 0.9), k % 2 == 0 ? 2 : 30,
                    rnd.nextBoolean());
            int n = 1 + rnd.nextInt(3000);
            double[][] in = RandomNets.inputs(rnd, n), out = new double[4][n];
            new BatchKernel(net.topology()).forward(net.parameters(), in, n, out);

            assertThat(NetFileRoundTripProperties.queries(net, in)).as("net %d", k).isEqualTo(out);
        }
    }

    @Test
    void interleavedInputsAndShuffledLinksEvaluateBitForBit() throws Exception {
        SplittableRandom rnd = new SplittableRandom(5);
        int interleaved = 0;
        for (int k = 0; k < 50; k++) {
            NetFile written = RandomNets.file(RandomNets.network(rnd, 1 + rnd.nextInt(6), 0.5, 2, true), rnd);
            ObjectNode doc = RandomNets.shuffleLinks(RandomNets.interleaveInputs(written.toJson(), rnd), rnd);
            interleaved += inputsInterleaved(doc) ? 1 : 0;

            NetFile read = NetFile.fromJson(Json.parse(Json.write(doc)), Path.of("reordered.json"));

            double[][] in = RandomNets.inputs(rnd, 200);
            assertThat(read.network().forward(in, 200)).isEqualTo(written.network().forward(in, 200));
            assertThat(read.network()).isEqualTo(written.network());
        }
        assertThat(interleaved).as("files whose inputs are not all first").isGreaterThan(10);
    }

    /**
     * A hand-written file: inputs interleaved with hidden nodes, and hidden nodes listed in an order other than
     * the writer's. Expected values are computed here from the definition, summing each node's links in the order
     * the format specifies (sources in the order inputs, hidden, outputs, each in file order).
     */
    @Test
    void handWrittenFileInAnotherTopologicalOrderEvaluatesAsSpecified() throws Exception {
        String json = """
                {"format": "evojoint-net", "version": 1,
                 "nodes": [
                   {"id": 0, "role": "input", "name": "w"},
                   {"id": 20, "role": "hidden", "activation": "tanh", "bias": 0.25},
                   {"id": 1, "role": "input", "name": "x"},
                   {"id": 10, "role": "hidden", "activation": "logistic", "bias": -0.5},
                   {"id": 2, "role": "input"},
                   {"id": 30, "role": "output", "activation": "identity", "bias": 0.1},
                   {"id": 3, "role": "input"},
                   {"id": 31, "role": "output", "activation": "logistic", "bias": 0},
                   {"id": 32, "role": "output", "activation": "tanh", "bias": -0.2},
                   {"id": 33, "role": "output", "activation": "identity", "bias": 0.3}],
                 "links": [
                   {"from": 10, "to": 30, "weight": 1.5},
                   {"from": 20, "to": 30, "weight": -0.75},
                   {"from": 0, "to": 20, "weight": 2},
                   {"from": 1, "to": 10, "weight": -1.25},
                   {"from": 20, "to": 10, "weight": 0.5},
                   {"from": 2, "to": 31, "weight": 3},
                   {"from": 30, "to": 31, "weight": -2},
                   {"from": 3, "to": 32, "weight": 0.125},
                   {"from": 31, "to": 33, "weight": 1},
                   {"from": 0, "to": 33, "weight": -0.5}],
                 "io": {"target": "correction", "limbAxis": "Y"},
                 "constraint": {"type": "cone", "center": "Y", "radiusDeg": 20}}
                """;
        NetFile net = NetFile.fromJson(Json.parse(json), Path.of("hand.json"));
        double w = 0.5, x = -0.5, y = 0.5, z = -0.5;

        double h20 = Activation.TANH.apply(0.25 + 2 * w);
        double h10 = Activation.LOGISTIC.apply(-0.5 + -1.25 * x + 0.5 * h20);
        double o30 = 0.1 + (-0.75 * h20 + 1.5 * h10); // sources 20 then 10: the order they are listed in
        double o31 = Activation.LOGISTIC.apply(0 + 3 * y + -2 * o30);
        double o32 = Activation.TANH.apply(-0.2 + 0.125 * z);
        double o33 = 0.3 + -0.5 * w + 1 * o31;
        double[] out = new double[4];
        net.network().newQuery().evaluate(new double[] {w, x, y, z}, 0, out, 0);

        assertThat(out).containsExactly(o30, o31, o32, o33);
        Topology t = net.network().topology();
        assertThat(List.of(t.nodeId(4), t.nodeId(5))).as("hidden nodes in file order").containsExactly(20, 10);
        assertThat(t.role(8)).isEqualTo(NodeRole.OUTPUT);
    }

    private static boolean inputsInterleaved(ObjectNode doc) {
        ArrayNode nodes = (ArrayNode) doc.get("nodes");
        for (int i = 0; i < 4; i++) {
            if (!nodes.get(i).get("role").asText().equals("input")) {
                return true;
            }
        }
        return false;
    }
}
