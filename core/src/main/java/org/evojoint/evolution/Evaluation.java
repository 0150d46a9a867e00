package org.evojoint.evolution;

import org.evojoint.network.Topology;

/**
 * An individual's trained network and scores.
 *
 * @param topology      the decoded, pruned network
 * @param params        its trained parameters
 * @param fitness       {@code a1 / (1 + validationSse) + a2 / (1 + links)}
 * @param validationSse SSE on the validation split (the model error of the fitness)
 * @param validationMse MSE on the validation split
 * @param trainingMse   MSE on the training split after training
 * @param epochs        epochs trained (weight updates made)
 * @param epochBudget   epochs the genome allowed
 * @param initialStep   RPROP initial step used
 */
public record Evaluation(Topology topology, double[] params, double fitness, double validationSse,
                         double validationMse, double trainingMse, int epochs, int epochBudget, double initialStep) {

    public int links() {
        return topology.linkCount();
    }

    public int hidden() {
        return topology.hiddenCount();
    }
}
