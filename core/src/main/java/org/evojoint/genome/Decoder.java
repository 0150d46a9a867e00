package org.evojoint.genome;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.network.Activation;
import org.evojoint.network.Topology;

/**
 * Decodes genomes into phenotypes, pruning what cannot matter.
 *
 * <p>A hidden node is <b>active</b> when it is expressed and lies on a path from an input to an output through
 * expressed nodes and switched-on links: it receives input from an active node and reaches an output. Links
 * are kept between active nodes only (inputs and outputs are always active). Unexpressed and dead nodes'
 * bits are introns. Every bit string decodes to a valid feed-forward network, because links only go from
 * lower- to higher-numbered nodes.
 */
public final class Decoder {

    private Decoder() {
    }

    public static Phenotype decode(GenomeLayout layout, BitGenome g) {
        if (g.length() != layout.length()) {
            throw new IllegalArgumentException("the genome has " + g.length() + " bits, the layout " + layout.length());
        }
        int n = layout.nodeCount(), in = layout.inputCount(), out = layout.outputCount();
        Activation[] act = new Activation[n];
        boolean[] expressed = new boolean[n];
        for (int j = 0; j < n; j++) {
            if (j < in) {
                expressed[j] = true;
            } else {
                act[j] = layout.activation(g, j);
                expressed[j] = act[j] != null;
            }
        }
        // forward: reached from an input through expressed nodes
        boolean[] reached = new boolean[n];
        for (int j = 0; j < n; j++) {
            if (j < in) {
                reached[j] = true;
                continue;
            }
            if (!expressed[j]) {
                continue;
            }
            for (int i = 0; i < j && !reached[j]; i++) {
                reached[j] = reached[i] && layout.linkOn(g, i, j);
            }
        }
        // backward: reaches an output through expressed nodes
        boolean[] reaches = new boolean[n];
        for (int j = n - 1; j >= in; j--) {
            if (j >= n - out) {
                reaches[j] = true;
                continue;
            }
            if (!expressed[j]) {
                continue;
            }
            for (int k = j + 1; k < n && !reaches[j]; k++) {
                reaches[j] = reaches[k] && layout.linkOn(g, j, k);
            }
        }
        boolean[] active = new boolean[n];
        int[] index = new int[n];
        List<Integer> ids = new ArrayList<>();
        for (int j = 0; j < n; j++) {
            active[j] = j < in || j >= n - out || (expressed[j] && reached[j] && reaches[j]);
            index[j] = -1;
            if (active[j]) {
                index[j] = ids.size();
                ids.add(j);
            }
        }
        int m = ids.size();
        Activation[] pAct = new Activation[m];
        double[] gain = new double[m];
        int[] nodeId = new int[m];
        for (int p = 0; p < m; p++) {
            int j = ids.get(p);
            nodeId[p] = j;
            pAct[p] = act[j];
            gain[p] = act[j] == null ? 1 : layout.gain(g, act[j]);
        }
        List<int[]> links = new ArrayList<>();
        for (int j = in; j < n; j++) {
            if (!active[j]) {
                continue;
            }
            for (int i = 0; i < j; i++) {
                if (active[i] && layout.linkOn(g, i, j)) {
                    links.add(new int[] {index[i], index[j]});
                }
            }
        }
        int[] from = new int[links.size()], to = new int[links.size()];
        for (int l = 0; l < links.size(); l++) {
            from[l] = links.get(l)[0];
            to[l] = links.get(l)[1];
        }
        Topology t = new Topology(in, out, pAct, gain, nodeId, from, to);
        return new Phenotype(t, layout.epochs(g), layout.initialStep(g));
    }
}
