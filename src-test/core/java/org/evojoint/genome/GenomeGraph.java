package org.evojoint.genome;

import java.util.ArrayDeque;
import java.util.Deque;

import org.evojoint.network.Topology;

/** Breadth-first searches written for the tests, independent of {@link Decoder}'s single-pass marking. */
final class GenomeGraph {

    private GenomeGraph() {
    }

    /** Whether node {@code j} of the genome's N nodes can carry signal: an input, an output or an expressed hidden. */
    static boolean usable(GenomeLayout layout, BitGenome g, int j) {
        return j < layout.inputCount() || !layout.isHidden(j) || layout.activation(g, j) != null;
    }

    /** The genome nodes that lie on a path from an input to an output through usable nodes and switched-on links. */
    static boolean[] activeNodes(GenomeLayout layout, BitGenome g) {
        int n = layout.nodeCount();
        boolean[][] edge = new boolean[n][n];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                edge[i][j] = usable(layout, g, i) && usable(layout, g, j) && layout.linkOn(g, i, j);
            }
        }
        boolean[] fwd = new boolean[n], bwd = new boolean[n];
        Deque<Integer> q = new ArrayDeque<>();
        for (int i = 0; i < layout.inputCount(); i++) {
            fwd[i] = true;
            q.add(i);
        }
        while (!q.isEmpty()) {
            int i = q.poll();
            for (int j = 0; j < n; j++) {
                if (edge[i][j] && !fwd[j]) {
                    fwd[j] = true;
                    q.add(j);
                }
            }
        }
        for (int o = n - layout.outputCount(); o < n; o++) {
            bwd[o] = true;
            q.add(o);
        }
        while (!q.isEmpty()) {
            int j = q.poll();
            for (int i = 0; i < n; i++) {
                if (edge[i][j] && !bwd[i]) {
                    bwd[i] = true;
                    q.add(i);
                }
            }
        }
        boolean[] active = new boolean[n];
        for (int j = 0; j < n; j++) {
            active[j] = !layout.isHidden(j) || (fwd[j] && bwd[j]);
        }
        return active;
    }

    /** In a topology: the nodes reachable from some input, and the nodes from which some output is reachable. */
    static boolean[][] reach(Topology t) {
        int n = t.nodeCount();
        boolean[] fwd = new boolean[n], bwd = new boolean[n];
        for (int i = 0; i < t.inputCount(); i++) {
            fwd[i] = true;
        }
        for (int o = n - t.outputCount(); o < n; o++) {
            bwd[o] = true;
        }
        boolean changed = true;
        while (changed) { // fixed point, order-free
            changed = false;
            for (int l = 0; l < t.linkCount(); l++) {
                if (fwd[t.from(l)] && !fwd[t.to(l)]) {
                    fwd[t.to(l)] = changed = true;
                }
                if (bwd[t.to(l)] && !bwd[t.from(l)]) {
                    bwd[t.from(l)] = changed = true;
                }
            }
        }
        return new boolean[][] {fwd, bwd};
    }
}
