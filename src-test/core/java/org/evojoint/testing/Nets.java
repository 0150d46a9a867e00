package org.evojoint.testing;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.dataset.PatternSet;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;

/** Random networks and pattern sets for the network, training and evolution tests. */
public final class Nets {

    private Nets() {
    }

    /**
     * A random 4-input, 4-output GMLP with {@code hidden} hidden nodes: each forward link present with
     * probability {@code density}, plus a hidden-to-hidden chain, a skip link from an input to an output and a
     * link between two outputs, so every test topology has all the link kinds. Activations are drawn from all
     * three templates; gains are 1 or drawn from [1/4, 4] when {@code gains}.
     */
    public static Topology randomTopology(Rng rng, int hidden, double density, boolean gains) {
        int inputs = 4, outputs = 4, n = inputs + hidden + outputs;
        Activation[] act = new Activation[n];
        double[] gain = new double[n];
        Activation[] all = Activation.values();
        for (int j = 0; j < n; j++) {
            gain[j] = 1;
            if (j >= inputs) {
                act[j] = all[rng.nextInt(all.length)];
                if (gains) {
                    gain[j] = Math.pow(2, rng.nextDouble(-2, 2));
                }
            }
        }
        List<int[]> links = new ArrayList<>();
        for (int j = inputs; j < n; j++) {
            for (int i = 0; i < j; i++) {
                boolean forced = (i >= inputs && i == j - 1 && j < inputs + hidden) // hidden chain
                        || (i == 0 && j == n - 1)                                  // skip: input -> output
                        || (i == n - 2 && j == n - 1);                             // output -> output
                if (forced || rng.nextDouble() < density) {
                    links.add(new int[] {i, j});
                }
            }
        }
        int[] from = new int[links.size()], to = new int[links.size()];
        for (int l = 0; l < from.length; l++) {
            from[l] = links.get(l)[0];
            to[l] = links.get(l)[1];
        }
        return new Topology(inputs, outputs, act, gain, null, from, to);
    }

    /** Parameters uniform in [-range, range]. */
    public static double[] randomParams(Topology t, double range, Rng rng) {
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = rng.nextDouble(-range, range);
        }
        return p;
    }

    /** {@code n} patterns with inputs and targets uniform in [-1, 1] (not quaternions: the kernels do not care). */
    public static PatternSet randomPatterns(int n, Rng rng) {
        double[][] in = new double[4][n], out = new double[4][n];
        for (int c = 0; c < 4; c++) {
            for (int i = 0; i < n; i++) {
                in[c][i] = rng.nextDouble(-1, 1);
                out[c][i] = rng.nextDouble(-1, 1);
            }
        }
        return PatternSet.of(in, out, new boolean[n]);
    }
}
