package org.evojoint.evolution;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.function.LongSupplier;

import org.evojoint.config.EvolutionConfig;
import org.evojoint.genome.BitGenome;
import org.evojoint.random.Rng;

/**
 * The simple genetic algorithm of NetJEN: a generational GA over Modified Miller Matrix genomes.
 *
 * <p>One generation is a pure step {@code next(state) -> state}: select parents by tournament, recombine pairs
 * by two-point crossover (with probability {@code crossoverRate}), flip bits, optionally keep the best
 * {@code elitism} individuals unchanged, and evaluate the new population. All GA randomness comes from one
 * generator seeded from {@code evolution.seed}, used in a fixed order on one thread; the generator's state is part
 * of the {@link EvolutionState}, so a run resumed from a checkpoint continues exactly as it would have.
 */
public final class GeneticAlgorithm {

    private final EvolutionProblem problem;
    private final EvolutionConfig evo;
    private final PopulationEvaluator evaluator;
    private final TournamentSelector selector;
    private final BitFlipMutation mutation;
    private final LongSupplier clock;

    public GeneticAlgorithm(EvolutionProblem problem, EvolutionConfig evo) {
        this(problem, evo, System::nanoTime);
    }

    /** With an injected clock (nanoseconds), which only the timing statistics use. */
    public GeneticAlgorithm(EvolutionProblem problem, EvolutionConfig evo, LongSupplier clock) {
        this.problem = problem;
        this.evo = evo;
        this.evaluator = new PopulationEvaluator(problem, evo.seed());
        this.selector = new TournamentSelector(evo.tournamentSize(), evo.winProbability());
        this.mutation = new BitFlipMutation(mutationRate(evo, problem.layout().length()));
        this.clock = clock;
    }

    /** The per-bit mutation rate in use (resolved from {@code 1 / genome length} when not configured). */
    public double mutationRate() {
        return mutation.rate();
    }

    /** The per-bit mutation rate {@code evo} gives a genome of {@code length} bits. */
    public static double mutationRate(EvolutionConfig evo, int length) {
        return evo.mutationRate().orElse(length == 0 ? 0 : 1.0 / length);
    }

    /** Creates and evaluates the initial population (generation 0). */
    public EvolutionState start(ExecutorService executor, EvolutionListener listener) throws InterruptedException {
        return start(executor, listener, new RunControl());
    }

    private EvolutionState start(ExecutorService executor, EvolutionListener listener, RunControl control)
            throws InterruptedException {
        long t0 = clock.getAsLong();
        listener.generationStarted(0, evo.generations());
        Rng rng = Rng.stream(evo.seed(), 0);
        List<PopulationEvaluator.Candidate> candidates = new ArrayList<>();
        for (int i = 0; i < evo.population(); i++) {
            candidates.add(new PopulationEvaluator.Candidate(problem.layout().random(rng, evo.initialDensity()), null, null));
        }
        List<Individual> pop = evaluator.evaluate(candidates, 0, executor, listener, control);
        return complete(0, pop, rng, null, -1, List.of(), 0, t0, listener);
    }

    /** Breeds and evaluates the generation after {@code s}. */
    public EvolutionState next(EvolutionState s, ExecutorService executor, EvolutionListener listener)
            throws InterruptedException {
        return next(s, executor, listener, new RunControl());
    }

    private EvolutionState next(EvolutionState s, ExecutorService executor, EvolutionListener listener,
                                RunControl control) throws InterruptedException {
        long t0 = clock.getAsLong();
        int gen = s.generation() + 1;
        listener.generationStarted(gen, evo.generations());
        Rng rng = Rng.fromState(s.rngState());
        List<Individual> parents = s.population();
        List<PopulationEvaluator.Candidate> next = new ArrayList<>(evo.population());
        for (int e : eliteIndices(parents, Math.min(evo.elitism(), evo.population()))) {
            Individual elite = parents.get(e);
            next.add(new PopulationEvaluator.Candidate(elite.genome(), elite.evaluation(), null));
        }
        int length = problem.layout().length();
        while (next.size() < evo.population()) {
            Individual a = parents.get(selector.select(parents, rng));
            Individual b = parents.get(selector.select(parents, rng));
            BitGenome ca = a.genome(), cb = b.genome();
            if (length > 0 && rng.nextDouble() < evo.crossoverRate()) {
                BitGenome[] kids = TwoPointCrossover.cross(ca, cb, TwoPointCrossover.cutPoints(length, rng));
                ca = kids[0];
                cb = kids[1];
            }
            ca = mutation.mutate(ca, rng);
            cb = mutation.mutate(cb, rng);
            next.add(new PopulationEvaluator.Candidate(ca, null, evo.lamarckian() ? a.evaluation() : null));
            if (next.size() < evo.population()) {
                next.add(new PopulationEvaluator.Candidate(cb, null, evo.lamarckian() ? b.evaluation() : null));
            }
        }
        List<Individual> pop = evaluator.evaluate(next, gen, executor, listener, control);
        return complete(gen, pop, rng, s.best(), s.bestGeneration(), s.history(), s.elapsedSeconds(), t0, listener);
    }

    /** Runs from {@code state} (null: from scratch) until {@code evolution.generations} generations are done. */
    public EvolutionState run(EvolutionState state, ExecutorService executor, EvolutionListener listener)
            throws InterruptedException {
        return run(state, executor, listener, new RunControl());
    }

    /**
     * Runs from {@code state} (null: from scratch) until {@code evolution.generations} generations are done, or
     * until {@code control} stops it. Between generations it honours a pause. A stop abandons the generation in
     * progress: the result is then the state after the last completed generation ({@code state} itself when
     * none completed here, so null when the run stopped before completing generation 0), and the listener hears
     * {@link EvolutionListener#stopped}.
     */
    public EvolutionState run(EvolutionState state, ExecutorService executor, EvolutionListener listener,
                              RunControl control) throws InterruptedException {
        EvolutionState s = state;
        try {
            if (s == null) {
                s = start(executor, listener, control);
            }
            while (s.generation() + 1 < evo.generations()) {
                if (Thread.interrupted()) { // consumed, as by every method that throws InterruptedException
                    throw new InterruptedException();
                }
                if (control.awaitBetweenGenerations(s.generation(), listener)) {
                    throw new PopulationEvaluator.Stopped();
                }
                s = next(s, executor, listener, control);
            }
        } catch (PopulationEvaluator.Stopped stop) {
            listener.stopped(s == null ? -1 : s.generation());
        }
        return s;
    }

    private EvolutionState complete(int gen, List<Individual> pop, Rng rng, Individual best, int bestGen,
                                    List<GenerationStats> history, double elapsed, long t0, EvolutionListener listener) {
        int top = eliteIndices(pop, 1).get(0);
        Individual champion = pop.get(top);
        if (best == null || champion.fitness() > best.fitness()) {
            best = champion;
            bestGen = gen;
        }
        double seconds = (clock.getAsLong() - t0) / 1e9;
        GenerationStats stats = stats(gen, pop, champion, best, seconds, elapsed + seconds);
        List<GenerationStats> h = new ArrayList<>(history);
        h.add(stats);
        EvolutionState s = new EvolutionState(gen, pop, rng.state(), best, bestGen, h, elapsed + seconds);
        listener.generationCompleted(Generation.of(stats, pop), s);
        return s;
    }

    private static GenerationStats stats(int gen, List<Individual> pop, Individual champion, Individual best,
                                         double seconds, double elapsed) {
        double f = 0, hidden = 0, links = 0, epochs = 0;
        for (Individual i : pop) {
            f += i.fitness();
            hidden += i.evaluation().hidden();
            links += i.evaluation().links();
            epochs += i.evaluation().epochs();
        }
        int n = pop.size();
        Evaluation c = champion.evaluation();
        return new GenerationStats(gen, c.fitness(), f / n, c.validationSse(), c.validationMse(), c.hidden(),
                c.links(), c.epochs(), hidden / n, links / n, epochs / n, best.fitness(), seconds, elapsed);
    }

    /** Indices of the {@code k} fittest (ties: lower index first). */
    static List<Integer> eliteIndices(List<Individual> pop, int k) {
        List<Integer> idx = new ArrayList<>();
        for (int i = 0; i < pop.size(); i++) {
            idx.add(i);
        }
        idx.sort((a, b) -> {
            int c = Double.compare(pop.get(b).fitness(), pop.get(a).fitness());
            return c != 0 ? c : Integer.compare(a, b);
        });
        return idx.subList(0, k);
    }
}
