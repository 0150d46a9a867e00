package org.evojoint.evolution;

import org.evojoint.genome.BitGenome;
import org.evojoint.network.Network;

/**
 * One evaluated member of a generation, as a viewer sees it. Immutable: the genome and the network are.
 *
 * @param index         its position in its generation's population (0-based); -1 for a run's best individual
 *                      that is no longer in the population it is reported with
 * @param genome        its genome
 * @param network       the decoded network with its trained parameters (gains not folded)
 * @param fitness       its fitness
 * @param validationSse SSE on the validation split
 * @param validationMse MSE on the validation split
 * @param trainingMse   MSE on the training split after training
 * @param hidden        active hidden nodes
 * @param links         links
 * @param epochs        epochs trained
 * @param epochBudget   epochs its genome allowed
 * @param initialStep   RPROP initial step used
 */
public record Member(int index, BitGenome genome, Network network, double fitness, double validationSse,
                     double validationMse, double trainingMse, int hidden, int links, int epochs, int epochBudget,
                     double initialStep) {

    public Member {
        if (index < -1 || genome == null || network == null) {
            throw new IllegalArgumentException("a member needs an index >= -1, a genome and a network");
        }
    }

    /** The member at {@code index} of a population. */
    public static Member of(int index, Individual i) {
        Evaluation e = i.evaluation();
        return new Member(index, i.genome(), e.network(), e.fitness(), e.validationSse(), e.validationMse(),
                e.trainingMse(), e.hidden(), e.links(), e.epochs(), e.epochBudget(), e.initialStep());
    }
}
