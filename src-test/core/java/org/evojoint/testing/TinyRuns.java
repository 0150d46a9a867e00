package org.evojoint.testing;

import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.evolution.Evaluation;
import org.evojoint.evolution.EvolutionProblem;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.Fitness;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.evolution.Individual;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.Json;
import org.evojoint.network.Topology;

/** Small evolution problems that run in well under a second, and exact fingerprints of their states. */
public final class TinyRuns {

    private TinyRuns() {
    }

    /**
     * The paper's regular cone with 60/30/30 patterns, at most 4 hidden nodes, 6 individuals, 4 generations and
     * at most 20 epochs; {@code extraEvolution} members are merged into the evolution section, replacing these (e.g.
     * {@code "\"elitism\": 1"}).
     */
    public static RunConfig config(long seed, String extraEvolution) {
        return config(seed, extraEvolution, "");
    }

    /** {@link #config(long, String)} with {@code extraTraining} merged into the training section likewise. */
    public static RunConfig config(long seed, String extraEvolution, String extraTraining) {
        try {
            ObjectNode root = (ObjectNode) Json.parse("{\"name\": \"tiny\","
                    + " \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                    + " \"dataset\": {\"train\": 60, \"validation\": 30, \"test\": 30, \"seed\": 5},"
                    + " \"evolution\": {\"maxHidden\": 4, \"population\": 6, \"generations\": 4, \"seed\": " + seed
                    + "}, \"training\": {\"maxEpochs\": 20}}");
            ((ObjectNode) root.get("evolution")).setAll((ObjectNode) Json.parse("{" + extraEvolution + "}"));
            ((ObjectNode) root.get("training")).setAll((ObjectNode) Json.parse("{" + extraTraining + "}"));
            return ConfigReader.fromJson(root);
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException(e);
        }
    }

    public static EvolutionProblem problem(RunConfig c) {
        Dataset d = DatasetGenerator.generate(c.joint(), c.dataset());
        return new EvolutionProblem(new GenomeLayout(4, 4, c.evolution(), c.training()), d.train(), d.validation(),
                c.training(), new Fitness(c.evolution().regularizationWeight()));
    }

    /**
     * Everything in a state except wall times, doubles as their bit patterns: two states with equal fingerprints
     * are the same run.
     */
    public static String fingerprint(EvolutionState s) {
        StringBuilder sb = new StringBuilder();
        sb.append("generation ").append(s.generation()).append('\n');
        sb.append("rng");
        for (long w : s.rngState()) {
            sb.append(' ').append(w);
        }
        sb.append('\n');
        sb.append("best@").append(s.bestGeneration()).append(' ');
        individual(sb, s.best());
        for (Individual i : s.population()) {
            individual(sb, i);
        }
        for (GenerationStats g : s.history()) {
            sb.append("stats ").append(g.generation());
            for (double v : new double[] {g.bestFitness(), g.meanFitness(), g.bestSse(), g.bestMse(), g.bestHidden(),
                    g.bestLinks(), g.bestEpochs(), g.meanHidden(), g.meanLinks(), g.meanEpochs(), g.bestEverFitness()}) {
                sb.append(' ').append(bits(v));
            }
            sb.append('\n');
        }
        return sb.toString();
    }

    private static void individual(StringBuilder sb, Individual i) {
        Evaluation e = i.evaluation();
        sb.append(i.genome()).append(' ').append(topology(e.topology()));
        for (double v : new double[] {e.fitness(), e.validationSse(), e.validationMse(), e.trainingMse(),
                e.initialStep()}) {
            sb.append(' ').append(bits(v));
        }
        sb.append(' ').append(e.epochs()).append('/').append(e.epochBudget()).append(" params");
        for (double p : e.network().parameters()) {
            sb.append(' ').append(bits(p));
        }
        sb.append('\n');
    }

    private static String topology(Topology t) {
        List<String> parts = new ArrayList<>();
        for (int j = 0; j < t.nodeCount(); j++) {
            parts.add(t.nodeId(j) + ":" + t.activation(j) + ":" + bits(t.gain(j)));
        }
        for (int l = 0; l < t.linkCount(); l++) {
            parts.add(t.from(l) + ">" + t.to(l));
        }
        return String.join(",", parts);
    }

    private static String bits(double v) {
        return Long.toHexString(Double.doubleToRawLongBits(v));
    }
}
