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
import org.evojoint.network.Network;
import org.evojoint.network.Topology;

/**
 * The checkpoint file: an {@link EvolutionState} as JSON. Genomes are '0'/'1' strings; topologies are not stored
 * but decoded again from the genomes; doubles are written in full precision and random-generator words as
 * decimal strings, so a state reads back exactly.
 *
 * <p>Besides the state, a checkpoint records the digest of the configuration and of the dataset file it was
 * computed with, and a {@code checksum}: the SHA-256 of its own content in canonical form (every key but
 * {@code checksum}, object keys sorted, no whitespace, numbers as Jackson writes the values read). A checkpoint
 * whose checksum does not match was altered or damaged, and is refused: resuming it would silently give another
 * result.
 */
public final class CheckpointJson {

    public static final String FORMAT = "evojoint-checkpoint";
    public static final int VERSION = 2;
    static final String CHECKSUM = "checksum";
    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    private CheckpointJson() {
    }

    public static ObjectNode toJson(EvolutionState s, String configDigest, String datasetDigest) {
        ObjectNode o = F.objectNode();
        o.put("format", FORMAT);
        o.put("version", VERSION);
        o.put("configDigest", configDigest);
        o.put("datasetDigest", datasetDigest);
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
        return withChecksum(o);
    }

    /** {@code o} with its {@code checksum} (re)computed. */
    static ObjectNode withChecksum(ObjectNode o) {
        o.remove(CHECKSUM);
        o.put(CHECKSUM, checksum(o));
        return o;
    }

    /** The SHA-256 of {@code root}'s canonical form, its {@code checksum} member left out. */
    static String checksum(JsonNode root) {
        StringBuilder sb = new StringBuilder(1 << 16);
        canonical(root, sb, true);
        return Sha256.of(sb.toString());
    }

    private static void canonical(JsonNode n, StringBuilder sb, boolean top) {
        if (n.isObject()) {
            List<String> keys = new ArrayList<>();
            n.fieldNames().forEachRemaining(keys::add);
            java.util.Collections.sort(keys);
            sb.append('{');
            boolean first = true;
            for (String k : keys) {
                if (top && k.equals(CHECKSUM)) {
                    continue;
                }
                if (!first) {
                    sb.append(',');
                }
                first = false;
                sb.append(F.textNode(k)).append(':');
                canonical(n.get(k), sb, false);
            }
            sb.append('}');
        } else if (n.isArray()) {
            sb.append('[');
            for (int i = 0; i < n.size(); i++) {
                if (i > 0) {
                    sb.append(',');
                }
                canonical(n.get(i), sb, false);
            }
            sb.append(']');
        } else {
            sb.append(n); // a value node's JSON text
        }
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
        for (double v : e.network().parameters()) {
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

    /** The digest of the configuration a checkpoint was written for, without reading the rest. */
    public static String digest(JsonNode root) {
        return root.path("configDigest").asText("");
    }

    /** The digest of the dataset file a checkpoint was computed with. */
    public static String datasetDigest(JsonNode root) {
        return root.path("datasetDigest").asText("");
    }

    /**
     * Refuses a checkpoint that is not of this format and version, or whose checksum does not match its content,
     * with a one-line {@link InputFileException} naming {@code source}.
     */
    public static void verify(JsonNode root, Path source) {
        if (!FORMAT.equals(root.path("format").asText())) {
            throw new InputFileException(source, "unreadable checkpoint: not an evojoint checkpoint");
        }
        if (root.path("version").asInt(-1) != VERSION) {
            throw new InputFileException(source, "unreadable checkpoint: version " + root.path("version")
                    + " is not " + VERSION + " (checkpoints of older evojoint versions cannot be resumed)");
        }
        if (!root.path(CHECKSUM).isTextual() || !root.get(CHECKSUM).asText().equals(checksum(root))) {
            throw new InputFileException(source, "the checksum does not match the content: the checkpoint was"
                    + " altered or damaged, and resuming it would not continue the run it came from");
        }
    }

    /** Reads a checkpoint after {@link #verify verifying} it. */
    public static EvolutionState fromJson(JsonNode root, GenomeLayout layout, Path source) {
        verify(root, source);
        try {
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
        Evaluation e = new Evaluation(Network.of(t, params), n.get("fitness").asDouble(), n.get("validationSse").asDouble(),
                n.get("validationMse").asDouble(), n.get("trainingMse").asDouble(), n.get("epochs").asInt(),
                n.get("epochBudget").asInt(), n.get("initialStep").asDouble());
        return new Individual(g, e);
    }
}
