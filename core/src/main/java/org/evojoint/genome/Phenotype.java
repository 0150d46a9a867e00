package org.evojoint.genome;

import org.evojoint.network.Topology;

/**
 * What a genome expresses: the network topology (node ids are genome node indices) and the learn parameters.
 *
 * @param topology    the pruned network
 * @param epochs      training epochs
 * @param initialStep RPROP's initial step
 */
public record Phenotype(Topology topology, int epochs, double initialStep) {

    public int hiddenNodes() {
        return topology.hiddenCount();
    }

    public int links() {
        return topology.linkCount();
    }
}
