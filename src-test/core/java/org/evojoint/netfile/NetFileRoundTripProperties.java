package org.evojoint.netfile;

import org.evojoint.io.Json;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.network.Network;
import org.evojoint.network.QueryEvaluator;

import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/**
 * Writing a net and reading it back gives the same network, bit for bit, through both evaluators: random
 * topologies with skip links, hidden-to-hidden and output-to-output links, all three activations, and gains,
 * which writing folds into the weights.
 */
class NetFileRoundTripProperties {

    private static final int PATTERNS = 300; // two full tiles of the batch kernel and a partial one

    @Property(tries = 200, seed = "20260301")
    void readBackEvaluatesBitForBit(@ForAll long seed, @ForAll @IntRange(min = 0, max = 8) int hidden) throws Exception {
        SplittableRandom rnd = new SplittableRandom(seed);
        boolean large = rnd.nextBoolean(); // large weights drive logistic and tanh into their clamps
        Network original = RandomNets.network(rnd, hidden, rnd.nextDouble(0.1, 0.9), large ? 30 : 2, true);
        NetFile written = RandomNets.file(original, rnd);
        String text = Json.write(written.toJson());

        NetFile read = NetFile.fromJson(Json.parse(text), Path.of("net.json"));

        assertThat(read).isEqualTo(written);
        assertThat(Json.write(read.toJson())).isEqualTo(text);
        double[][] in = RandomNets.inputs(rnd, PATTERNS);
        double[][] expected = written.network().forward(in, PATTERNS);
        assertThat(read.network().forward(in, PATTERNS)).isEqualTo(expected);
        assertThat(queries(read.network(), in)).isEqualTo(expected);
        if (!large) { // with large weights, cancellation makes "rounding" large relative to the outputs
            assertFoldedAgrees(original, written.network(), in);
        }
    }

    @Example
    void everyFeatureSurvivesAFileOnDisk() throws Exception {
        SplittableRandom rnd = new SplittableRandom(7);
        Network original = RandomNets.everyFeature(rnd);
        NetFile written = RandomNets.file(original, rnd);
        Path dir = Files.createTempDirectory("netfile");
        Path path = dir.resolve("net.json");
        written.write(path);

        NetFile read = NetFile.read(path);

        assertThat(RandomNets.hasEveryFeature(original.topology())).isTrue();
        assertThat(read.network().topology().hasGains()).as("gains are folded into the weights").isFalse();
        assertThat(read).isEqualTo(written);
        double[][] in = RandomNets.inputs(rnd, PATTERNS);
        double[][] expected = written.network().forward(in, PATTERNS);
        assertThat(read.network().forward(in, PATTERNS)).isEqualTo(expected);
        assertThat(queries(read.network(), in)).isEqualTo(expected);
        assertFoldedAgrees(original, read.network(), in);
        Files.delete(path);
        Files.delete(dir);
    }

    @Example
    void provenanceIsKeptAndCopied() {
        SplittableRandom rnd = new SplittableRandom(3);
        NetFile f = RandomNets.file(RandomNets.network(rnd, 2, 0.5, 1, false), rnd);
        ObjectNode p = f.provenance();
        p.put("tampered", true);

        assertThat(f.provenance().has("tampered")).isFalse();
        assertThat(f.toJson().get("provenance").get("createdBy").asText()).isEqualTo("RandomNets");
    }

    /** Every pattern through the single-query evaluator, component-major like the batch output. */
    static double[][] queries(Network net, double[][] in) {
        int n = in[0].length;
        double[][] out = new double[4][n];
        QueryEvaluator q = net.newQuery();
        double[] x = new double[4], y = new double[4];
        for (int i = 0; i < n; i++) {
            for (int c = 0; c < 4; c++) {
                x[c] = in[c][i];
            }
            q.evaluate(x, 0, y, 0);
            for (int c = 0; c < 4; c++) {
                out[c][i] = y[c];
            }
        }
        return out;
    }

    /** Folding gains changes the arithmetic, not the function: agreement to rounding. */
    private static void assertFoldedAgrees(Network withGains, Network folded, double[][] in) {
        double[][] a = withGains.forward(in, PATTERNS), b = folded.forward(in, PATTERNS);
        for (int c = 0; c < 4; c++) {
            for (int i = 0; i < PATTERNS; i++) {
                assertThat(Math.abs(a[c][i] - b[c][i])).as("output %d of pattern %d", c, i)
                        .isLessThanOrEqualTo(1e-12 * Math.max(1, Math.abs(a[c][i])));
            }
        }
    }
}
