package org.evojoint.experiment;

import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigWriter;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Split;
import org.evojoint.metrics.ErrorReport;

/**
 * The JSON renderings of run results, in one place: {@code summary.json} and {@code evolve --json}, the
 * {@code train --json} summary, and the provenance written into net files. The engine returns typed records;
 * only this class turns them into JSON.
 */
public final class ResultJson {

    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    private ResultJson() {
    }

    /** Metrics keyed by split label, in split order. */
    public static ObjectNode metrics(Map<Split, ErrorReport> metrics) {
        ObjectNode o = F.objectNode();
        metrics.forEach((s, r) -> o.set(s.label(), ErrorReportJson.of(r)));
        return o;
    }

    /** {@code summary.json} of an evolution (see docs/evolution.md). */
    public static ObjectNode summary(EvolutionResult r) {
        ObjectNode summary = F.objectNode();
        summary.put("name", r.name());
        summary.put("generations", r.generations());
        summary.put("population", r.population());
        summary.put("evolutionSeed", r.evolutionSeed());
        summary.put("datasetSeed", r.datasetSeed());
        summary.put("bestGeneration", r.bestGeneration());
        summary.put("fitness", r.fitness());
        ObjectNode network = summary.putObject("network");
        network.put("hidden", r.hidden());
        network.put("links", r.links());
        network.put("epochs", r.epochs());
        network.put("epochBudget", r.epochBudget());
        network.put("initialStep", r.initialStep());
        summary.set("metrics", metrics(r.metrics()));
        summary.put("wallSeconds", r.wallSeconds());
        summary.put("threads", r.threads());
        summary.put("mutationRate", r.mutationRate());
        summary.put("genomeBits", r.genomeBits());
        return summary;
    }

    /** The thread count a {@code summary.json} records (the only value of it not recomputed from the checkpoint). */
    static int threads(JsonNode summary) {
        return summary.path("threads").asInt(1);
    }

    /** The provenance of {@code best-net.json}. */
    public static ObjectNode provenance(RunConfig config, EvolutionResult r) {
        ObjectNode p = F.objectNode();
        p.put("createdBy", "evojoint evolve");
        p.set("config", ConfigWriter.toJson(config));
        p.put("evolutionSeed", r.evolutionSeed());
        p.put("generation", r.bestGeneration());
        p.put("fitness", r.fitness());
        p.set("metrics", metrics(r.metrics()));
        return p;
    }

    /** The summary {@code train --json} prints. */
    public static ObjectNode summary(TrainingSummary s) {
        ObjectNode o = F.objectNode();
        o.put("epochs", s.epochs());
        o.put("stopped", s.stopped());
        o.put("trainingMse", s.trainingMse());
        o.put("hidden", s.hidden());
        o.put("links", s.links());
        o.put("seconds", s.seconds());
        o.set("metrics", metrics(s.metrics()));
        return o;
    }

    /** The provenance of {@code trained-net.json}. */
    public static ObjectNode provenance(RunConfig config, long seed, TrainingSummary s) {
        ObjectNode p = F.objectNode();
        p.put("createdBy", "evojoint train");
        p.set("config", ConfigWriter.toJson(config));
        p.put("seed", seed);
        p.put("epochs", s.epochs());
        p.set("metrics", metrics(s.metrics()));
        return p;
    }
}
