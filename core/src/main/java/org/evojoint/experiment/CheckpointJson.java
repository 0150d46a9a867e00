package org.evojoint.experiment;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.evolution.Evaluation;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.evolution.Individual;
import org.evojoint.genome.BitGenome;
import org.evojoint.genome.Decoder;
import org.evojoint.genome.GenomeLayout;
import org.evojoint.io.InputFileException;
import org.evojoint.network.Topology;

/**
 * The checkpoint file: an {@link EvolutionState} as JSON. Genomes are '0'/'1' strings; topologies are not stored
 * but decoded again from the genomes; doubles are written in full precision and random-generator words as
 * decimal strings, so a state reads back exactly.
 */
public final class CheckpointJson {

    public static final String FORMAT = "evojoint-checkpoint";
    public static final int VERSION = 1;
    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    private CheckpointJson() {
    }

    public static ObjectNode toJson(EvolutionState s, String configDigest) {
        ObjectNode o = F.objectNode();
        o.put("format", FORMAT);
        o.put("version", VERSION);
        o.put("configDigest", configDigest);
        o.put("generation", s.generation());
        ArrayNode rng = o.putArray("rngState");
        for (long w : s.rngState()) {
            rng.add(Long.toString(w));
        }
        o.put("elapsedSeconds", s.elapsedSeconds());
        o.put("bestGeneration", s.bestGeneration());
        o.set("best", individual(s.best()));
        ArrayNode pop = o.putArray("population");
        s.population().forEach(i -> pop.add(individual(i)));
        ArrayNode hist = o.putArray("history");
        s.history().forEach(h -> hist.add(stats(h)));
        return o;
    }

    private static ObjectNode individual(Individual ind) {
        Evaluation e = ind.evaluation();
        ObjectNode o = F.objectNode();
        o.put("genome", ind.genome().toString());
        o.put("fitness", e.fitness());
        o.put("validationSse", e.validationSse());
        o.put("validationMse", e.validationMse());
        o.put("trainingMse", e.trainingMse());
        o.put("epochs", e.epochs());
        o.put("epochBudget", e.epochBudget());
        o.put("initialStep", e.initialStep());
        o.put("hidden", e.hidden());
        o.put("links", e.links());
        ArrayNode p = o.putArray("params");
        for (double v : e.params()) {
            p.add(v);
        }
        return o;
    }

    static ObjectNode stats(GenerationStats g) {
        ObjectNode o = F.objectNode();
        o.put("generation", g.generation());
        o.put("bestFitness", g.bestFitness());
        o.put("meanFitness", g.meanFitness());
        o.put("bestSse", g.bestSse());
        o.put("bestMse", g.bestMse());
        o.put("bestHidden", g.bestHidden());
        o.put("bestLinks", g.bestLinks());
        o.put("bestEpochs", g.bestEpochs());
        o.put("meanHidden", g.meanHidden());
        o.put("meanLinks", g.meanLinks());
        o.put("meanEpochs", g.meanEpochs());
        o.put("bestEverFitness", g.bestEverFitness());
        o.put("seconds", g.seconds());
        o.put("elapsedSeconds", g.elapsedSeconds());
        return o;
    }

    /** The digest a checkpoint was written for, without reading the rest. */
    public static String digest(JsonNode root) {
        return root.path("configDigest").asText("");
    }

    public static EvolutionState fromJson(JsonNode root, GenomeLayout layout, Path source) {
        try {
            if (!FORMAT.equals(root.path("format").asText()) || root.path("version").asInt(-1) != VERSION) {
                throw new IllegalArgumentException("not an evojoint checkpoint of version " + VERSION);
            }
            long[] rng = new long[4];
            JsonNode r = root.get("rngState");
            if (r == null || !r.isArray() || r.size() != 4) {
                throw new IllegalArgumentException("rngState must have 4 words");
            }
            for (int i = 0; i < 4; i++) {
                rng[i] = Long.parseLong(r.get(i).asText());
            }
            List<Individual> pop = new ArrayList<>();
            for (JsonNode n : array(root, "population")) {
                pop.add(individual(n, layout));
            }
            List<GenerationStats> hist = new ArrayList<>();
            for (JsonNode h : array(root, "history")) {
                hist.add(new GenerationStats(h.get("generation").asInt(), h.get("bestFitness").asDouble(),
                        h.get("meanFitness").asDouble(), h.get("bestSse").asDouble(), h.get("bestMse").asDouble(),
                        h.get("bestHidden").asInt(), h.get("bestLinks").asInt(), h.get("bestEpochs").asInt(),
                        h.get("meanHidden").asDouble(), h.get("meanLinks").asDouble(), h.get("meanEpochs").asDouble(),
                        h.get("bestEverFitness").asDouble(), h.get("seconds").asDouble(),
                        h.get("elapsedSeconds").asDouble()));
            }
            int generation = root.get("generation").asInt();
            if (hist.size() != generation + 1 || pop.isEmpty()) {
                throw new IllegalArgumentException("the checkpoint's history does not match its generation");
            }
            return new EvolutionState(generation, pop, rng, individual(root.get("best"), layout),
                    root.get("bestGeneration").asInt(), hist, root.get("elapsedSeconds").asDouble());
        } catch (RuntimeException e) {
            throw new InputFileException(source, "unreadable checkpoint: " + e.getMessage());
        }
    }

    private static Iterable<JsonNode> array(JsonNode root, String key) {
        JsonNode a = root.get(key);
        if (a == null || !a.isArray()) {
            throw new IllegalArgumentException(key + " must be an array");
        }
        return a;
    }

    private static Individual individual(JsonNode n, GenomeLayout layout) {
        BitGenome g = BitGenome.parse(n.get("genome").asText());
        Topology t = Decoder.decode(layout, g).topology();
        JsonNode p = n.get("params");
        if (p.size() != t.parameterCount()) {
            throw new IllegalArgumentException("an individual's parameters do not match its genome");
        }
        double[] params = new double[p.size()];
        for (int i = 0; i < params.length; i++) {
            params[i] = p.get(i).asDouble();
        }
        Evaluation e = new Evaluation(t, params, n.get("fitness").asDouble(), n.get("validationSse").asDouble(),
                n.get("validationMse").asDouble(), n.get("trainingMse").asDouble(), n.get("epochs").asInt(),
                n.get("epochBudget").asInt(), n.get("initialStep").asDouble());
        return new Individual(g, e);
    }
}
