package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicInteger;

import org.evojoint.config.RunConfig;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** A seed reproduces a run exactly, whatever the thread count; elitism and the best-so-far bookkeeping. */
class GeneticAlgorithmTest {

    private static ExecutorService one, three;

    @BeforeAll
    static void pools() {
        one = Executors.newFixedThreadPool(1);
        three = Executors.newFixedThreadPool(3);
    }

    @AfterAll
    static void shutdown() {
        one.shutdownNow();
        three.shutdownNow();
    }

    private static EvolutionState run(RunConfig c, ExecutorService pool, EvolutionListener l) throws Exception {
        return new GeneticAlgorithm(TinyRuns.problem(c), c.evolution()).run(null, pool, l);
    }

    @Test
    void oneThreadAndThreeThreadsGiveTheSameRun() throws Exception {
        RunConfig c = TinyRuns.config(42, "\"evolveInitialStep\": true, \"evolveActivations\": true");

        EvolutionState a = run(c, one, EvolutionListener.NONE);
        EvolutionState b = run(c, three, EvolutionListener.NONE);

        assertThat(a.generation()).isEqualTo(3);
        assertThat(a.history()).hasSize(4);
        assertThat(a.population()).hasSize(6);
        assertThat(TinyRuns.fingerprint(b)).isEqualTo(TinyRuns.fingerprint(a));
    }

    @Test
    void sameSeedSameRunDifferentSeedDifferentRun() throws Exception {
        RunConfig c = TinyRuns.config(7, "");

        String a = TinyRuns.fingerprint(run(c, three, EvolutionListener.NONE));
        String b = TinyRuns.fingerprint(run(c, three, EvolutionListener.NONE));
        EvolutionState other = run(TinyRuns.config(8, ""), three, EvolutionListener.NONE);

        assertThat(b).isEqualTo(a);
        assertThat(TinyRuns.fingerprint(other)).isNotEqualTo(a);
        EvolutionState first = run(c, one, EvolutionListener.NONE);
        assertThat(other.population().get(0).genome()).isNotEqualTo(first.population().get(0).genome());
    }

    @Test
    void elitismKeepsTheBestOfGenerationFromGettingWorse() throws Exception {
        RunConfig c = TinyRuns.config(3, "\"elitism\": 1, \"generations\": 6");

        EvolutionState s = run(c, three, EvolutionListener.NONE);

        List<GenerationStats> h = s.history();
        for (int g = 1; g < h.size(); g++) {
            assertThat(h.get(g).bestFitness()).as("generation %d", g).isGreaterThanOrEqualTo(h.get(g - 1).bestFitness());
        }
    }

    @Test
    void bestSoFarIsTheEarliestFittestOfAllGenerations() throws Exception {
        RunConfig c = TinyRuns.config(11, "\"generations\": 5");
        AtomicInteger evaluated = new AtomicInteger(), completed = new AtomicInteger();
        double[] bestSeen = {Double.NEGATIVE_INFINITY};
        int[] bestGen = {-1};
        EvolutionListener l = new EvolutionListener() {
            @Override
            public void individualEvaluated(int generation, int done, int total) {
                evaluated.incrementAndGet();
            }

            @Override
            public void generationCompleted(Generation g, EvolutionState state) {
                GenerationStats stats = g.stats();
                assertThat(state.generation()).isEqualTo(completed.getAndIncrement());
                for (Individual i : state.population()) {
                    if (i.fitness() > bestSeen[0]) {
                        bestSeen[0] = i.fitness();
                        bestGen[0] = state.generation();
                    }
                }
                double genBest = state.population().stream().mapToDouble(Individual::fitness).max().orElseThrow();
                assertThat(stats.bestFitness()).isEqualTo(genBest);
                assertThat(stats.bestEverFitness()).isEqualTo(bestSeen[0]);
                assertThat(state.best().fitness()).isEqualTo(bestSeen[0]);
                assertThat(state.bestGeneration()).isEqualTo(bestGen[0]);
                double mean = state.population().stream().mapToDouble(Individual::fitness).sum() / 6;
                assertThat(stats.meanFitness()).isCloseTo(mean, org.assertj.core.api.Assertions.within(1e-15));
            }
        };

        run(c, three, l);

        assertThat(completed.get()).isEqualTo(5);
        assertThat(evaluated.get()).isEqualTo(5 * 6);
    }

    @Test
    void anInjectedClockOnlyChangesTheTimes() throws Exception {
        RunConfig c = TinyRuns.config(5, "\"generations\": 2");
        long[] t = {0};
        GeneticAlgorithm ga = new GeneticAlgorithm(TinyRuns.problem(c), c.evolution(), () -> t[0] += 500_000_000L);

        EvolutionState s = ga.run(null, one, EvolutionListener.NONE);

        assertThat(s.history().get(0).seconds()).isEqualTo(0.5);
        assertThat(s.history().get(1).elapsedSeconds()).isEqualTo(1.0);
        assertThat(s.elapsedSeconds()).isEqualTo(1.0);
        assertThat(TinyRuns.fingerprint(s)).isEqualTo(TinyRuns.fingerprint(run(c, three, EvolutionListener.NONE)));
    }

    @Test
    void theDefaultMutationRateIsOneOverTheGenomeLength() {
        RunConfig c = TinyRuns.config(1, "");
        EvolutionProblem p = TinyRuns.problem(c);

        assertThat(new GeneticAlgorithm(p, c.evolution()).mutationRate()).isEqualTo(1.0 / p.layout().length());
        RunConfig fixed = TinyRuns.config(1, "\"mutationRate\": 0.125");
        assertThat(new GeneticAlgorithm(TinyRuns.problem(fixed), fixed.evolution()).mutationRate()).isEqualTo(0.125);
    }

    @Test
    void elitesAreCarriedOverUnchanged() throws Exception {
        RunConfig c = TinyRuns.config(9, "\"elitism\": 2, \"generations\": 2");
        GeneticAlgorithm ga = new GeneticAlgorithm(TinyRuns.problem(c), c.evolution());
        EvolutionState g0 = ga.start(three, EvolutionListener.NONE);

        EvolutionState g1 = ga.next(g0, three, EvolutionListener.NONE);

        List<Integer> top = GeneticAlgorithm.eliteIndices(g0.population(), 2);
        assertThat(g1.population().get(0)).isEqualTo(g0.population().get(top.get(0)));
        assertThat(g1.population().get(0).evaluation()).isSameAs(g0.population().get(top.get(0)).evaluation());
        assertThat(g1.population().get(1).evaluation()).isSameAs(g0.population().get(top.get(1)).evaluation());
        assertThat(g0.population().get(top.get(0)).fitness())
                .isGreaterThanOrEqualTo(g0.population().get(top.get(1)).fitness());
    }

    @Test
    void lamarckianModeChangesOffspringButNotTheInitialPopulation() throws Exception {
        EvolutionState plain = run(TinyRuns.config(13, "\"generations\": 3, \"lamarckian\": false"), three, EvolutionListener.NONE);
        EvolutionState lamarck = run(TinyRuns.config(13, "\"generations\": 3, \"lamarckian\": true"), three,
                EvolutionListener.NONE);

        // generation 0 has no parents: same genomes, same evaluations
        assertThat(lamarck.history().get(0)).usingRecursiveComparison().ignoringFields("seconds", "elapsedSeconds")
                .isEqualTo(plain.history().get(0));
        Set<String> a = new HashSet<>(), b = new HashSet<>();
        plain.history().forEach(h -> a.add(Double.toString(h.meanFitness())));
        lamarck.history().forEach(h -> b.add(Double.toString(h.meanFitness())));
        assertThat(b).isNotEqualTo(a);
    }

    @Test
    void lamarckianChildrenOfUnchangedParentsContinueTheirParentsTraining() throws Exception {
        // no crossover, no mutation: every child is a copy of its first parent and must start from its weights
        RunConfig c = TinyRuns.config(17, "\"generations\": 2, \"lamarckian\": true, \"elitism\": 0,"
                + " \"crossoverRate\": 0, \"mutationRate\": 0, \"initialDensity\": 0.8");
        EvolutionProblem p = TinyRuns.problem(c);

        GeneticAlgorithm ga = new GeneticAlgorithm(p, c.evolution());
        EvolutionState g0 = ga.start(three, EvolutionListener.NONE);
        EvolutionState s = ga.next(g0, three, EvolutionListener.NONE);

        List<Individual> parents = g0.population();
        for (Individual child : s.population()) {
            boolean continued = false;
            for (Individual parent : parents) {
                if (parent.genome().equals(child.genome())) {
                    Evaluation e = parent.evaluation();
                    double[] again = c.training().trainer().train(e.topology(), e.network().parameters(), p.training(),
                            e.epochBudget(), e.initialStep()).params();
                    continued |= java.util.Arrays.equals(again, child.evaluation().network().parameters());
                }
            }
            assertThat(continued).as("child %s continues a parent's training", child.genome()).isTrue();
        }
    }
}
