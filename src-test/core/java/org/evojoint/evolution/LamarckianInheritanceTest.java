package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.config.RunConfig;
import org.evojoint.genome.BitGenome;
import org.evojoint.network.Activation;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.testing.TinyRuns;
import org.evojoint.training.TrainingResult;
import org.junit.jupiter.api.Test;

/** Offspring start from their parent's trained weights, matched by genome node ids. */
class LamarckianInheritanceTest {

    private static final Activation L = Activation.LOGISTIC, I = Activation.IDENTITY;

    @Test
    void weightsAndBiasesAreMatchedByGenomeNodeIdNotByPosition() {
        // parent: hidden genome nodes 5 and 7 (positions 4 and 5); child: hidden 5 and 6 (positions 4 and 5)
        Topology parent = new Topology(4, 4, new Activation[] {null, null, null, null, L, L, I, I, I, I},
                null, new int[] {0, 1, 2, 3, 5, 7, 12, 13, 14, 15},
                new int[] {0, 1, 4, 5, 4, 0}, new int[] {4, 5, 6, 6, 5, 9});
        Topology child = new Topology(4, 4, new Activation[] {null, null, null, null, L, L, I, I, I, I},
                null, new int[] {0, 1, 2, 3, 5, 6, 12, 13, 14, 15},
                new int[] {0, 1, 4, 5, 3}, new int[] {4, 5, 6, 6, 9});
        double[] pp = new double[parent.parameterCount()];
        for (int i = 0; i < pp.length; i++) {
            pp[i] = 100 + i;
        }
        Evaluation pe = new Evaluation(Network.of(parent, pp), 0.5, 1, 1, 1, 10, 10, 0.1);
        double[] init = new double[child.parameterCount()];
        java.util.Arrays.fill(init, -1);

        PopulationEvaluator.inherit(init, child, pe);

        // shared: 0 -> 5 and 5 -> 12 (genome ids), biases of 5 and of the outputs
        assertThat(init[child.linkIndex(0, 4)]).isEqualTo(pp[parent.linkIndex(0, 4)]);
        assertThat(init[child.linkIndex(4, 6)]).isEqualTo(pp[parent.linkIndex(4, 6)]);
        assertThat(init[child.biasIndex(4)]).isEqualTo(pp[parent.biasIndex(4)]);
        for (int o = 6; o < 10; o++) {
            assertThat(init[child.biasIndex(o)]).isEqualTo(pp[parent.biasIndex(o)]);
        }
        // not in the parent: 1 -> 6, 6 -> 12 and 3 -> 15 (the parent's 1 -> 7, 7 -> 12 and 0 -> 15 are others)
        assertThat(init[child.linkIndex(1, 5)]).isEqualTo(-1);
        assertThat(init[child.linkIndex(5, 6)]).isEqualTo(-1);
        assertThat(init[child.linkIndex(3, 9)]).isEqualTo(-1);
        assertThat(init[child.biasIndex(5)]).as("hidden 6 is new").isEqualTo(-1);
    }

    @Test
    void aChildIdenticalToItsParentResumesTrainingFromTheParentsWeights() {
        RunConfig c = TinyRuns.config(21, "\"maxHidden\": 3");
        EvolutionProblem problem = TinyRuns.problem(c);
        PopulationEvaluator ev = new PopulationEvaluator(problem, c.evolution().seed());
        BitGenome g = problem.layout().random(org.evojoint.random.Rng.seeded(4), 1.0);
        Evaluation parent = ev.evaluate(new PopulationEvaluator.Candidate(g, null, null), 0, 0);

        Evaluation lamarck = ev.evaluate(new PopulationEvaluator.Candidate(g, null, parent), 1, 0);
        Evaluation fresh = ev.evaluate(new PopulationEvaluator.Candidate(g, null, null), 1, 0);

        // the Lamarckian child is exactly "train the parent's trained weights again"
        TrainingResult again = c.training().trainer().train(parent.topology(), parent.network().parameters(),
                problem.training(), parent.epochBudget(), parent.initialStep());
        assertThat(lamarck.network().parameters()).isEqualTo(again.params());
        assertThat(lamarck.validationSse()).isEqualTo(new BatchKernel(parent.topology())
                .sse(again.params(), problem.validation()));
        assertThat(fresh.network().parameters()).isNotEqualTo(lamarck.network().parameters());
        assertThat(lamarck.fitness()).isNotEqualTo(fresh.fitness());
        // further training from trained weights does better on the training set than starting over
        assertThat(lamarck.trainingMse()).isLessThan(parent.trainingMse());
    }

    @Test
    void evaluationIsReproducibleAndDependsOnGenerationAndIndex() {
        RunConfig c = TinyRuns.config(22, "");
        EvolutionProblem problem = TinyRuns.problem(c);
        PopulationEvaluator ev = new PopulationEvaluator(problem, c.evolution().seed());
        BitGenome g = problem.layout().random(org.evojoint.random.Rng.seeded(5), 1.0);

        Evaluation a = ev.evaluate(new PopulationEvaluator.Candidate(g, null, null), 2, 3);
        Evaluation b = ev.evaluate(new PopulationEvaluator.Candidate(g, null, null), 2, 3);
        Evaluation other = ev.evaluate(new PopulationEvaluator.Candidate(g, null, null), 2, 4);

        assertThat(a.network().parameters()).isEqualTo(b.network().parameters());
        assertThat(a.fitness()).isEqualTo(b.fitness());
        assertThat(other.network().parameters()).isNotEqualTo(a.network().parameters());
        assertThat(a.fitness()).isEqualTo(problem.fitness().of(a.validationSse(), a.links()));
        assertThat(a.validationMse()).isEqualTo(a.validationSse() / (problem.validation().size() * 4.0));
    }
}
