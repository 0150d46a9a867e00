package org.evojoint.evolution;

import org.evojoint.network.Network;
import org.evojoint.network.Topology;

/**
 * An individual's trained network and scores. Immutable: the network is, and everything else is a number.
 *
 * @param network       the decoded, pruned topology with its trained parameters
 * @param fitness       {@code a1 / (1 + validationSse) + a2 / (1 + links)}
 * @param validationSse SSE on the validation split (the model error of the fitness)
 * @param validationMse MSE on the validation split
 * @param trainingMse   MSE on the training split after training
 * @param epochs        epochs trained (weight updates made)
 * @param epochBudget   epochs the genome allowed
 * @param initialStep   RPROP initial step used
 */
public record Evaluation(Network network, double fitness, double validationSse, double validationMse,
                         double trainingMse, int epochs, int epochBudget, double initialStep) {

    public Evaluation {
        if (network == null) {
            throw new IllegalArgumentException("an evaluation needs its network");
        }
    }

    public Topology topology() {
        return network.topology();
    }

    public int links() {
        return network.topology().linkCount();
    }

    public int hidden() {
        return network.topology().hiddenCount();
    }
}
