package org.evojoint.config;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.io.Json;
import org.evojoint.quaternion.Vec3;

/**
 * Writes a resolved configuration with every default spelled out, in the same keys {@link ConfigReader}
 * reads, so that {@code read(write(c))} equals {@code c}. Exceptions: {@code dataset.targetHemisphere} is
 * written only when it is not its default, {@code input}, and {@code dataset.boundaryShare} with its
 * {@code boundaryBandDeg} only when a share is set, so that configurations, run directories and nets written
 * before the keys existed are what is written now, byte for byte.
 */
public final class ConfigWriter {

    private static final JsonNodeFactory F = JsonNodeFactory.instance;

    private ConfigWriter() {
    }

    public static String toJsonString(RunConfig c) {
        return Json.write(toJson(c));
    }

    public static ObjectNode toJson(RunConfig c) {
        ObjectNode root = F.objectNode();
        root.put("name", c.name());
        root.put("description", c.description());
        root.putObject("limb").set("axis", direction(c.limbAxis()));
        root.set("constraint", constraint(c.constraint()));
        root.set("dataset", dataset(c.dataset()));
        root.set("evolution", evolution(c.evolution()));
        root.set("training", training(c.training()));
        return root;
    }

    private static ObjectNode evolution(EvolutionConfig e) {
        ObjectNode o = F.objectNode();
        o.put("generations", e.generations());
        o.put("population", e.population());
        o.put("maxHidden", e.maxHidden());
        o.put("connectivity", e.connectivity().label());
        o.put("hiddenLayers", e.hiddenLayers());
        o.put("evolveLinks", e.evolveLinks());
        o.put("evolveHidden", e.evolveHidden());
        o.put("evolveEpochs", e.evolveEpochs());
        o.put("evolveInitialStep", e.evolveInitialStep());
        o.put("evolveActivations", e.evolveActivations());
        o.put("evolveTemplates", e.evolveTemplates());
        ArrayNode acts = o.putArray("activations");
        e.activations().forEach(a -> acts.add(a.label()));
        o.put("hiddenActivation", e.hiddenActivation().label());
        o.put("outputActivation", e.outputActivation().label());
        o.put("regularizationWeight", e.regularizationWeight());
        o.put("tournamentSize", e.tournamentSize());
        o.put("winProbability", e.winProbability());
        o.put("crossoverRate", e.crossoverRate());
        if (e.mutationRate().isPresent()) {
            o.put("mutationRate", e.mutationRate().getAsDouble());
        } else {
            o.putNull("mutationRate");
        }
        o.put("elitism", e.elitism());
        o.put("lamarckian", e.lamarckian());
        o.put("initialDensity", e.initialDensity());
        o.put("minEpochs", e.minEpochs());
        o.put("epochBits", e.epochBits());
        o.put("seed", e.seed());
        return o;
    }

    private static ObjectNode training(TrainingConfig t) {
        ObjectNode o = F.objectNode();
        o.put("algorithm", t.rprop().variant().label());
        o.put("etaPlus", t.rprop().etaPlus());
        o.put("etaMinus", t.rprop().etaMinus());
        o.put("initialStep", t.rprop().initialStep());
        o.put("minStep", t.rprop().minStep());
        o.put("maxStep", t.rprop().maxStep());
        o.put("maxEpochs", t.maxEpochs());
        o.put("stopError", t.stopError());
        o.put("stopMeasure", t.stopMeasure().label());
        o.put("weightInit", t.weightInit().label());
        o.put("initRange", t.initRange());
        o.put("hidden", t.hidden());
        // written only when set, so that configurations without it stay byte for byte as before the key
        t.deadZone().ifPresent(z -> o.putObject("deadZone").put("percentile", z.percentile()).put("ratio", z.ratio())
                .put("validPatterns", z.validPatterns()));
        return o;
    }

    public static ObjectNode constraint(ConstraintConfig cc) {
        ObjectNode o = F.objectNode();
        o.put("type", cc.shape().label());
        o.set("center", direction(cc.center()));
        if (cc instanceof ConstraintConfig.Cone) {
            o.put("radiusDeg", ((ConstraintConfig.Cone) cc).radiusDeg());
        } else {
            ArrayNode vs = o.putArray("vertices");
            for (Vec3 v : ((ConstraintConfig.Polygon) cc).vertices()) {
                vs.add(vector(v));
            }
        }
        return o;
    }

    private static ObjectNode dataset(DatasetSpec d) {
        ObjectNode o = F.objectNode();
        o.put("sampler", d.sampler().label());
        if (d.sampler() instanceof SamplerSpec.SwingTwist) {
            SamplerSpec.SwingTwist st = (SamplerSpec.SwingTwist) d.sampler();
            o.putArray("twistRangeDeg").add(st.minDeg()).add(st.maxDeg());
        }
        if (d.sampler() instanceof SamplerSpec.Paper) {
            o.put("swingSpan", ((SamplerSpec.Paper) d.sampler()).span());
        }
        o.put("train", d.train());
        o.put("validation", d.validation());
        o.put("test", d.test());
        o.put("hemisphere", d.hemisphere().label());
        o.put("target", d.target().label());
        if (d.targetHemisphere() != TargetHemisphere.INPUT) {
            // written only when not the default, so that files written before the key stay byte-identical
            o.put("targetHemisphere", d.targetHemisphere().label());
        }
        if (d.invalidShare().isPresent()) {
            o.put("invalidShare", d.invalidShare().getAsDouble());
        } else {
            o.putNull("invalidShare");
        }
        // written only when set, so that files written before the keys stay byte-identical
        d.boundaryFocus().ifPresent(f -> o.put("boundaryShare", f.share()).put("boundaryBandDeg", f.bandDeg()));
        o.put("seed", d.seed());
        o.put("inputMode", d.inputMode().label());
        return o;
    }

    /** A principal axis as its name, any other direction as {@code [x, y, z]}. */
    public static com.fasterxml.jackson.databind.JsonNode direction(Vec3 v) {
        if (v.equals(Vec3.X)) {
            return F.textNode("X");
        }
        if (v.equals(Vec3.Y)) {
            return F.textNode("Y");
        }
        if (v.equals(Vec3.Z)) {
            return F.textNode("Z");
        }
        return vector(v);
    }

    public static ArrayNode vector(Vec3 v) {
        return F.arrayNode().add(v.x()).add(v.y()).add(v.z());
    }
}
