package org.evojoint.evolution;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;

import org.evojoint.genome.BitGenome;
import org.evojoint.genome.Decoder;
import org.evojoint.genome.Phenotype;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.random.Rng;
import org.evojoint.training.Trainer;
import org.evojoint.training.TrainingListener;
import org.evojoint.training.TrainingResult;
import org.evojoint.training.WeightInit;

/**
 * Decodes, trains and scores the individuals of a generation, in parallel on an injected executor. Each
 * individual draws its initial weights from its own stream, {@code Rng.stream(seed, 1, generation, index)},
 * and trains on one thread, so results do not depend on the number of threads or on scheduling. Every training
 * reports its epochs to the listener and checks the {@link RunControl} for a stop once per epoch; a stopped
 * generation is abandoned as a whole ({@link Stopped}).
 */
final class PopulationEvaluator {

    private final EvolutionProblem problem;
    private final long seed;

    PopulationEvaluator(EvolutionProblem problem, long seed) {
        this.problem = problem;
        this.seed = seed;
    }

    /** Thrown instead of returning a generation that a stop abandoned; the GA catches it. */
    static final class Stopped extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Stopped() {
            super("the run was stopped", null, false, false);
        }
    }

    /** A genome to evaluate; an elite carries its evaluation, a Lamarckian child its parent's weights. */
    record Candidate(BitGenome genome, Evaluation known, Evaluation inheritFrom) {
    }

    List<Individual> evaluate(List<Candidate> candidates, int generation, ExecutorService executor,
                              EvolutionListener listener, RunControl control) throws InterruptedException {
        AtomicInteger done = new AtomicInteger();
        int total = candidates.size();
        // longest first (epochs x parameters), so that no thread is left with a long job at the end of a
        // generation; results are collected by index, so the order of execution changes nothing else
        Integer[] order = new Integer[total];
        long[] cost = new long[total];
        for (int i = 0; i < total; i++) {
            order[i] = i;
            Candidate c = candidates.get(i);
            if (c.known() == null) {
                Phenotype ph = Decoder.decode(problem.layout(), c.genome());
                cost[i] = (long) ph.epochs() * ph.topology().parameterCount();
            }
        }
        java.util.Arrays.sort(order, (a, b) -> cost[a] != cost[b] ? Long.compare(cost[b], cost[a]) : Integer.compare(a, b));
        List<Future<Individual>> futures = new ArrayList<>(java.util.Collections.nCopies(total, null));
        for (int i : order) {
            Candidate c = candidates.get(i);
            int index = i;
            futures.set(i, executor.submit(() -> {
                if (control.isStopRequested()) {
                    throw new Stopped();
                }
                TrainingListener epochs = (epoch, sse) -> {
                    listener.trainingEpoch(generation, index, epoch, sse);
                    return !control.isStopRequested();
                };
                Individual ind = c.known() != null ? new Individual(c.genome(), c.known())
                        : new Individual(c.genome(), evaluate(c, generation, index, epochs));
                if (control.isStopRequested()) {
                    throw new Stopped();
                }
                listener.individualEvaluated(generation, done.incrementAndGet(), total);
                return ind;
            }));
        }
        List<Individual> out = new ArrayList<>(total);
        try {
            for (Future<Individual> f : futures) {
                out.add(f.get());
            }
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException) {
                throw (RuntimeException) cause;
            }
            throw new IllegalStateException(cause);
        } finally {
            for (Future<Individual> f : futures) {
                f.cancel(true);
            }
        }
        return out;
    }

    Evaluation evaluate(Candidate c, int generation, int index) {
        return evaluate(c, generation, index, TrainingListener.NONE);
    }

    private Evaluation evaluate(Candidate c, int generation, int index, TrainingListener epochs) {
        Phenotype ph = Decoder.decode(problem.layout(), c.genome());
        Topology t = ph.topology();
        var tc = problem.trainingConfig();
        Rng rng = Rng.stream(seed, 1, generation, index);
        double[] init = WeightInit.initialize(t, tc.weightInit(), tc.initRange(), rng);
        if (c.inheritFrom() != null) {
            inherit(init, t, c.inheritFrom());
        }
        Trainer trainer = tc.trainer();
        TrainingResult r = trainer.train(t, init, problem.training(), ph.epochs(), ph.initialStep(), epochs);
        if (r.cancelled()) {
            throw new Stopped();
        }
        double[] params = r.params();
        double vsse = new BatchKernel(t).sse(params, problem.validation());
        if (!Double.isFinite(vsse) || !allFinite(params)) {
            vsse = Double.MAX_VALUE; // a diverged network is simply unfit; keep finite weights for the record
            params = init;
        }
        double vmse = vsse / (problem.validation().size() * (double) t.outputCount());
        double fitness = problem.fitness().of(vsse, t.linkCount());
        return new Evaluation(Network.of(t, params), fitness, vsse, vmse, r.mse(), r.epochs(), ph.epochs(),
                ph.initialStep());
    }

    private static boolean allFinite(double[] a) {
        for (double v : a) {
            if (!Double.isFinite(v)) {
                return false;
            }
        }
        return true;
    }

    /**
     * Lamarckian inheritance: every link and bias that the parent's network also has (matched by genome node
     * ids) starts from the parent's trained value.
     */
    static void inherit(double[] params, Topology child, Evaluation parent) {
        Network pn = parent.network();
        Topology pt = pn.topology();
        int maxId = 0;
        for (int j = 0; j < pt.nodeCount(); j++) {
            maxId = Math.max(maxId, pt.nodeId(j));
        }
        for (int j = 0; j < child.nodeCount(); j++) {
            maxId = Math.max(maxId, child.nodeId(j));
        }
        int[] parentIndex = new int[maxId + 1];
        java.util.Arrays.fill(parentIndex, -1);
        for (int j = 0; j < pt.nodeCount(); j++) {
            parentIndex[pt.nodeId(j)] = j;
        }
        for (int l = 0; l < child.linkCount(); l++) {
            int pf = parentIndex[child.nodeId(child.from(l))], pto = parentIndex[child.nodeId(child.to(l))];
            if (pf >= 0 && pto >= 0) {
                int pl = pt.linkIndex(pf, pto);
                if (pl >= 0) {
                    params[l] = pn.weight(pl);
                }
            }
        }
        for (int j = child.inputCount(); j < child.nodeCount(); j++) {
            int pj = parentIndex[child.nodeId(j)];
            if (pj >= pt.inputCount()) {
                params[child.biasIndex(j)] = pn.bias(pj);
            }
        }
    }
}
