package org.evojoint.evolution;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.genome.BitGenome;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;

/** Populations with given fitness values, for the selection tests. */
final class Populations {

    private static final Topology TINY = Topology.layered(4, 0, 4, null, Activation.IDENTITY);

    private Populations() {
    }

    static List<Individual> withFitness(double... fitness) {
        List<Individual> pop = new ArrayList<>();
        for (double f : fitness) {
            Evaluation e = new Evaluation(Network.of(TINY, new double[TINY.parameterCount()]), f, 0, 0, 0, 0, 0, 0.1);
            pop.add(new Individual(BitGenome.zeros(1), e));
        }
        return pop;
    }
}
