package org.evojoint.config;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.OptionalDouble;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.constraint.InvalidConstraintException;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.network.Activation;
import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;
import org.evojoint.quaternion.Vec3;

/**
 * Reads run configurations strictly: unknown keys, wrong types and out-of-range values are
 * {@link ConfigException}s naming the key; a degenerate constraint is reported at the constraint key.
 */
public final class ConfigReader {

    /** Largest split size accepted (patterns), to catch typos before they exhaust memory. */
    public static final int MAX_SPLIT = 10_000_000;

    private ConfigReader() {
    }

    /** Reads and resolves the configuration file {@code path}. */
    public static RunConfig read(Path path) {
        JsonNode root = Json.readTree(path);
        return fromJson(root);
    }

    /** Parses and resolves configuration text. */
    public static RunConfig parse(String json) {
        try {
            return fromJson(Json.parse(json));
        } catch (JsonProcessingException e) {
            throw new ConfigException("", Json.describe(e));
        }
    }

    public static RunConfig fromJson(JsonNode root) {
        Section top = Section.root(root);
        String name = top.string("name", "");
        String description = top.string("description", "");
        Section limb = top.section("limb");
        Vec3 axis = limb.direction("axis", Vec3.Y);
        limb.finish();
        if (!top.has("constraint")) {
            throw new ConfigException("constraint", "is required");
        }
        ConstraintConfig constraint = constraint(top.section("constraint"), axis);
        DatasetSpec dataset = dataset(top.section("dataset"));
        TrainingConfig training = training(top.section("training"));
        EvolutionConfig evolution = evolution(top.section("evolution"), training);
        top.finish();
        return new RunConfig(name, description, axis, constraint, dataset, evolution, training);
    }

    private static ConstraintConfig constraint(Section s, Vec3 limbAxis) {
        String type = s.choice("type", null, List.of("cone", "polygon"));
        if (type == null) {
            throw new ConfigException(s.path("type"), "is required (\"cone\" or \"polygon\")");
        }
        ConstraintConfig c;
        if (type.equals("cone")) {
            Vec3 center = s.direction("center", limbAxis);
            double r = s.requiredNumber("radiusDeg", 0, 180, false, false);
            c = new ConstraintConfig.Cone(center, r);
        } else {
            Vec3 center = s.requiredDirection("center");
            List<Vec3> vertices = s.requiredDirections("vertices");
            c = new ConstraintConfig.Polygon(center, vertices);
        }
        s.finish();
        try {
            c.build();
        } catch (InvalidConstraintException e) {
            throw new ConfigException(s.path(type.equals("cone") ? "radiusDeg" : "vertices"), e.getMessage());
        }
        return c;
    }

    private static TrainingConfig training(Section s) {
        TrainingConfig d = TrainingConfig.DEFAULT;
        RpropSettings r = d.rprop();
        RpropVariant variant = RpropVariant.fromLabel(s.choice("algorithm", r.variant().label(),
                List.of("rprop+", "rprop-", "irprop+", "irprop-")));
        double etaPlus = s.number("etaPlus", r.etaPlus(), 1, 100);
        if (etaPlus == 1) {
            throw new ConfigException(s.path("etaPlus"), "must be greater than 1");
        }
        double etaMinus = s.number("etaMinus", r.etaMinus(), 0, 1);
        if (etaMinus == 0 || etaMinus == 1) {
            throw new ConfigException(s.path("etaMinus"), "must be strictly between 0 and 1");
        }
        double initialStep = s.number("initialStep", r.initialStep(), 1e-12, 1e6);
        double minStep = s.number("minStep", r.minStep(), 1e-300, 1e6);
        double maxStep = s.number("maxStep", r.maxStep(), 1e-12, 1e6);
        if (minStep > initialStep) {
            throw new ConfigException(s.path("minStep"), "must not exceed training.initialStep (" + initialStep + ")");
        }
        if (maxStep < initialStep) {
            throw new ConfigException(s.path("maxStep"), "must not be below training.initialStep (" + initialStep + ")");
        }
        int maxEpochs = (int) s.integer("maxEpochs", d.maxEpochs(), 1, 10_000_000);
        double stopError = s.number("stopError", d.stopError(), 0, 1e300);
        StopMeasure measure = StopMeasure.fromLabel(s.choice("stopMeasure", d.stopMeasure().label(),
                List.of("sse", "sse-per-pattern", "mse")));
        String init = s.choice("weightInit", d.weightInit(), List.of(WeightInit.UNIFORM, WeightInit.FAN_IN));
        double range = s.number("initRange", d.initRange(), 0, 1e3);
        int hidden = (int) s.integer("hidden", d.hidden(), 0, 1000);
        s.finish();
        return new TrainingConfig(new RpropSettings(variant, etaPlus, etaMinus, initialStep, minStep, maxStep),
                maxEpochs, stopError, measure, init, range, hidden);
    }

    private static EvolutionConfig evolution(Section s, TrainingConfig training) {
        EvolutionConfig d = EvolutionConfig.DEFAULT;
        List<String> names = List.of("logistic", "tanh", "identity");
        int generations = (int) s.integer("generations", d.generations(), 1, 1_000_000);
        int population = (int) s.integer("population", d.population(), 2, 100_000);
        int maxHidden = (int) s.integer("maxHidden", d.maxHidden(), 0, 1000);
        String connectivity = s.choice("connectivity", d.connectivity(), EvolutionConfig.CONNECTIVITIES);
        int hiddenLayers = (int) s.integer("hiddenLayers", d.hiddenLayers(), 0, Math.max(1, maxHidden));
        boolean evolveLinks = s.bool("evolveLinks", d.evolveLinks());
        boolean evolveHidden = s.bool("evolveHidden", d.evolveHidden());
        boolean evolveEpochs = s.bool("evolveEpochs", d.evolveEpochs());
        boolean evolveInitialStep = s.bool("evolveInitialStep", d.evolveInitialStep());
        boolean evolveActivations = s.bool("evolveActivations", d.evolveActivations());
        boolean evolveTemplates = s.bool("evolveTemplates", d.evolveTemplates());
        List<String> acts = s.choices("activations", names);
        List<Activation> activations = new ArrayList<>();
        for (String a : acts == null ? names : acts) {
            activations.add(Activation.fromLabel(a));
        }
        Activation hidden = Activation.fromLabel(s.choice("hiddenActivation", d.hiddenActivation().label(), names));
        Activation output = Activation.fromLabel(s.choice("outputActivation", d.outputActivation().label(), names));
        double a2 = s.number("regularizationWeight", d.regularizationWeight(), 0, 1);
        int tournament = (int) s.integer("tournamentSize", d.tournamentSize(), 1, population);
        double win = s.number("winProbability", d.winProbability(), 0, 1);
        if (win == 0) {
            throw new ConfigException(s.path("winProbability"), "must be greater than 0");
        }
        double crossover = s.number("crossoverRate", d.crossoverRate(), 0, 1);
        double mutation = s.optionalNumber("mutationRate", 0, 1);
        int elitism = (int) s.integer("elitism", d.elitism(), 0, population - 1);
        boolean lamarckian = s.bool("lamarckian", d.lamarckian());
        double density = s.number("initialDensity", d.initialDensity(), 0, 1);
        int minEpochs = (int) s.integer("minEpochs", Math.min(d.minEpochs(), training.maxEpochs()), 0,
                training.maxEpochs());
        int epochBits = (int) s.integer("epochBits", d.epochBits(), 1, 20);
        long seed = s.integer("seed", d.seed(), Long.MIN_VALUE, Long.MAX_VALUE);
        s.finish();
        return new EvolutionConfig(generations, population, maxHidden, connectivity, hiddenLayers, evolveLinks,
                evolveHidden, evolveEpochs, evolveInitialStep, evolveActivations, evolveTemplates, activations,
                hidden, output, a2, tournament, win, crossover, mutation, elitism, lamarckian, density, minEpochs,
                epochBits, seed);
    }

    private static DatasetSpec dataset(Section s) {
        String samplerName = s.choice("sampler", "swing", List.of("swing", "swing-twist", "uniform"));
        double[] twist = s.range("twistRangeDeg", -180, 180);
        SamplerSpec sampler;
        switch (samplerName) {
            case "swing-twist":
                sampler = twist == null ? new SamplerSpec.SwingTwist(-180, 180)
                        : new SamplerSpec.SwingTwist(twist[0], twist[1]);
                break;
            case "uniform":
                sampler = new SamplerSpec.Uniform();
                break;
            default:
                sampler = new SamplerSpec.Swing();
                break;
        }
        if (twist != null && !(sampler instanceof SamplerSpec.SwingTwist)) {
            throw new ConfigException(s.path("twistRangeDeg"), "applies only to the sampler \"swing-twist\"");
        }
        int train = (int) s.integer("train", 1000, 1, MAX_SPLIT);
        int validation = (int) s.integer("validation", 500, 0, MAX_SPLIT);
        int test = (int) s.integer("test", 1000, 0, MAX_SPLIT);
        HemisphereMode hemisphere = HemisphereMode.fromLabel(
                s.choice("hemisphere", "as-sampled", List.of("as-sampled", "canonical", "both")));
        TargetKind target = TargetKind.fromLabel(s.choice("target", "correction", List.of("correction", "corrected")));
        double share = s.optionalNumber("invalidShare", 0, 1);
        long seed = s.integer("seed", 1, Long.MIN_VALUE, Long.MAX_VALUE);
        InputMode inputMode = InputMode.fromLabel(s.choice("inputMode", "swing", List.of("swing", "quaternion")));
        s.finish();
        return new DatasetSpec(sampler, train, validation, test, hemisphere, target,
                Double.isNaN(share) ? OptionalDouble.empty() : OptionalDouble.of(share), seed, inputMode);
    }
}
