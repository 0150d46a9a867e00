package org.evojoint.config;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalDouble;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.io.JsonObjectReader;
import org.evojoint.network.Activation;
import org.evojoint.quaternion.Vec3;
import org.evojoint.training.RpropSettings;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;

/**
 * Reads run configurations strictly: unknown keys, wrong types and out-of-range values are
 * {@link ConfigException}s naming the key. The reader checks types and fills in defaults; the ranges are the
 * configuration values' own rules (their constructors), so a value built in code is checked as one read here.
 */
public final class ConfigReader {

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
        try {
            return runConfig(JsonObjectReader.root(root, "the configuration must be a JSON object"));
        } catch (InvalidValueException e) {
            throw ConfigException.of(e);
        }
    }

    private static RunConfig runConfig(JsonObjectReader top) {
        Profile profile = top.choice("profile", Profile.EVOJOINT, Profile.class);
        String name = top.string("name", "");
        String description = top.string("description", "");
        JsonObjectReader limb = top.object("limb");
        Vec3 axis = direction(limb, "axis", Vec3.Y);
        limb.finish();
        ConstraintConfig constraint = constraint(top.requiredObject("constraint"), axis);
        DatasetSpec dataset = dataset(top.object("dataset"), profile.dataset());
        TrainingConfig training = training(top.object("training"), profile.training());
        EvolutionConfig evolution = evolution(top.object("evolution"), training, profile.evolution());
        top.finish();
        return new RunConfig(name, description, axis, constraint, dataset, evolution, training);
    }

    /**
     * The constraint object {@code s} (a configuration's {@code constraint}, and a net file's), whose cone centre
     * defaults to {@code limbAxis}. Problems are {@link InvalidValueException}s at {@code s}'s keys.
     */
    public static ConstraintConfig constraint(JsonObjectReader s, Vec3 limbAxis) {
        ConstraintConfig.Shape shape = s.requiredChoice("type", ConstraintConfig.Shape.class);
        ConstraintConfig c;
        if (shape == ConstraintConfig.Shape.CONE) {
            Vec3 center = direction(s, "center", limbAxis);
            double r = s.requiredNumber("radiusDeg");
            s.finish();
            c = new ConstraintConfig.Cone(center, r);
        } else {
            Vec3 center = requiredDirection(s, "center");
            List<Vec3> vertices = directions(s, "vertices");
            s.finish();
            c = new ConstraintConfig.Polygon(center, vertices);
        }
        return c;
    }

    private static TrainingConfig training(JsonObjectReader s, TrainingConfig d) {
        RpropSettings r = d.rprop();
        RpropVariant variant = s.choice("algorithm", r.variant(), RpropVariant.class);
        double etaPlus = s.number("etaPlus", r.etaPlus());
        double etaMinus = s.number("etaMinus", r.etaMinus());
        double initialStep = s.number("initialStep", r.initialStep());
        double minStep = s.number("minStep", r.minStep());
        double maxStep = s.number("maxStep", r.maxStep());
        RpropSettings rprop = new RpropSettings(variant, etaPlus, etaMinus, initialStep, minStep, maxStep);
        int maxEpochs = s.int32("maxEpochs", d.maxEpochs());
        double stopError = s.number("stopError", d.stopError());
        StopMeasure measure = s.choice("stopMeasure", d.stopMeasure(), StopMeasure.class);
        WeightInit init = s.choice("weightInit", d.weightInit(), WeightInit.class);
        double range = s.number("initRange", d.initRange());
        int hidden = s.int32("hidden", d.hidden());
        java.util.Optional<DeadZoneSpec> zone = java.util.Optional.empty();
        if (s.has("deadZone")) {
            JsonObjectReader z = s.requiredObject("deadZone");
            zone = java.util.Optional.of(new DeadZoneSpec(z.number("percentile", DeadZoneSpec.DEFAULT.percentile()),
                    z.number("ratio", DeadZoneSpec.DEFAULT.ratio()),
                    z.int32("validPatterns", DeadZoneSpec.DEFAULT.validPatterns())));
            z.finish();
        }
        s.finish();
        return new TrainingConfig(rprop, maxEpochs, stopError, measure, init, range, hidden, zone);
    }

    private static EvolutionConfig evolution(JsonObjectReader s, TrainingConfig training, EvolutionConfig d) {
        EvolutionConfig.Builder b = d.toBuilder();
        b.generations(s.int32("generations", d.generations()))
                .population(s.int32("population", d.population()))
                .maxHidden(s.int32("maxHidden", d.maxHidden()))
                .connectivity(s.choice("connectivity", d.connectivity(), Connectivity.class))
                .hiddenLayers(s.int32("hiddenLayers", d.hiddenLayers()))
                .evolveLinks(s.bool("evolveLinks", d.evolveLinks()))
                .evolveHidden(s.bool("evolveHidden", d.evolveHidden()))
                .evolveEpochs(s.bool("evolveEpochs", d.evolveEpochs()))
                .evolveInitialStep(s.bool("evolveInitialStep", d.evolveInitialStep()))
                .evolveActivations(s.bool("evolveActivations", d.evolveActivations()))
                .evolveTemplates(s.bool("evolveTemplates", d.evolveTemplates()));
        List<Activation> acts = s.choices("activations", Activation.class);
        b.activations(acts == null ? d.activations() : acts)
                .hiddenActivation(s.choice("hiddenActivation", d.hiddenActivation(), Activation.class))
                .outputActivation(s.choice("outputActivation", d.outputActivation(), Activation.class))
                .regularizationWeight(s.number("regularizationWeight", d.regularizationWeight()))
                .tournamentSize(s.int32("tournamentSize", d.tournamentSize()))
                .winProbability(s.number("winProbability", d.winProbability()))
                .crossoverRate(s.number("crossoverRate", d.crossoverRate()))
                .mutationRate(s.optionalNumber("mutationRate"))
                .elitism(s.int32("elitism", d.elitism()))
                .lamarckian(s.bool("lamarckian", d.lamarckian()))
                .initialDensity(s.number("initialDensity", d.initialDensity()))
                // a default above a small epoch limit would be an error the user did not make
                .minEpochs(s.int32("minEpochs", Math.min(d.minEpochs(), training.maxEpochs())))
                .epochBits(s.int32("epochBits", d.epochBits()))
                .seed(s.integer("seed", d.seed()));
        s.finish();
        return b.build();
    }

    private static DatasetSpec dataset(JsonObjectReader s, DatasetSpec d) {
        SamplerSpec.Kind kind = s.choice("sampler", d.sampler().kind(), SamplerSpec.Kind.class);
        double[] twist = twistRange(s);
        OptionalDouble swingSpan = s.optionalNumber("swingSpan");
        SamplerSpec sampler;
        switch (kind) {
            case SWING_TWIST:
                sampler = twist == null ? new SamplerSpec.SwingTwist(-180, 180)
                        : new SamplerSpec.SwingTwist(twist[0], twist[1]);
                break;
            case UNIFORM:
                sampler = new SamplerSpec.Uniform();
                break;
            case PAPER:
                sampler = new SamplerSpec.Paper(swingSpan.orElse(SamplerSpec.Paper.DEFAULT_SPAN));
                break;
            default:
                sampler = new SamplerSpec.Swing();
                break;
        }
        if (twist != null && kind != SamplerSpec.Kind.SWING_TWIST) {
            throw s.fail("twistRangeDeg", "applies only to the sampler \""
                    + SamplerSpec.Kind.SWING_TWIST.label() + "\"");
        }
        if (swingSpan.isPresent() && kind != SamplerSpec.Kind.PAPER) {
            throw s.fail("swingSpan", "applies only to the sampler \"" + SamplerSpec.Kind.PAPER.label() + "\"");
        }
        int train = s.int32("train", d.train());
        int validation = s.int32("validation", d.validation());
        int test = s.int32("test", d.test());
        HemisphereMode hemisphere = s.choice("hemisphere", d.hemisphere(), HemisphereMode.class);
        TargetKind target = s.choice("target", d.target(), TargetKind.class);
        TargetHemisphere targetHemisphere = s.choice("targetHemisphere", d.targetHemisphere(),
                TargetHemisphere.class);
        OptionalDouble share = s.optionalNumber("invalidShare");
        Optional<BoundaryFocus> focus = boundaryFocus(s);
        long seed = s.integer("seed", d.seed());
        InputMode inputMode = s.choice("inputMode", d.inputMode(), InputMode.class);
        s.finish();
        return new DatasetSpec(sampler, train, validation, test, hemisphere, target, share, seed, inputMode,
                targetHemisphere, focus);
    }

    /**
     * {@code boundaryShare} with its {@code boundaryBandDeg}, or empty when the share is absent (or null). A band
     * without a share would do nothing, so it is refused; the writer writes it only with a share.
     */
    private static Optional<BoundaryFocus> boundaryFocus(JsonObjectReader s) {
        OptionalDouble share = s.optionalNumber("boundaryShare");
        OptionalDouble band = s.optionalNumber("boundaryBandDeg");
        if (share.isEmpty()) {
            if (band.isPresent()) {
                throw s.fail("boundaryBandDeg", "needs dataset.boundaryShare: the band is where the training"
                        + " split's share of patterns near the boundary is counted");
            }
            return Optional.empty();
        }
        return Optional.of(new BoundaryFocus(share.getAsDouble(), band.orElse(BoundaryFocus.DEFAULT_BAND_DEG)));
    }

    /** {@code [min, max]}, or null when absent; the range rule is {@link SamplerSpec.SwingTwist}'s. */
    private static double[] twistRange(JsonObjectReader s) {
        JsonNode v = s.value("twistRangeDeg");
        if (v == null) {
            return null;
        }
        if (!v.isArray() || v.size() != 2 || !v.get(0).isNumber() || !v.get(1).isNumber()) {
            throw s.fail("twistRangeDeg", "must be an array of two numbers [min, max], got "
                    + JsonObjectReader.describe(v));
        }
        String where = s.path("twistRangeDeg");
        return new double[] {JsonObjectReader.number(v.get(0), where), JsonObjectReader.number(v.get(1), where)};
    }

    /** A direction: {@code "X"}, {@code "Y"}, {@code "Z"} or a non-zero {@code [x, y, z]}, normalised. */
    private static Vec3 direction(JsonObjectReader s, String key, Vec3 def) {
        JsonNode v = s.value(key);
        return v == null ? def : toDirection(s.path(key), v);
    }

    /** The required direction at {@code key} of {@code s}, as {@link #direction} reads one. */
    public static Vec3 requiredDirection(JsonObjectReader s, String key) {
        JsonNode v = s.value(key);
        if (v == null) {
            throw s.fail(key, "is required");
        }
        return toDirection(s.path(key), v);
    }

    /** A list of directions given as vectors or axis names (the polygon checks how many). */
    private static List<Vec3> directions(JsonObjectReader s, String key) {
        JsonNode v = s.value(key);
        if (v == null) {
            throw s.fail(key, "is required");
        }
        if (!v.isArray()) {
            throw s.fail(key, "must be an array of [x, y, z] directions, got " + JsonObjectReader.describe(v));
        }
        List<Vec3> out = new ArrayList<>();
        for (int i = 0; i < v.size(); i++) {
            out.add(toDirection(s.path(key) + "[" + i + "]", v.get(i)));
        }
        return out;
    }

    private static Vec3 toDirection(String where, JsonNode v) {
        if (v.isTextual()) {
            try {
                return Vec3.axis(v.asText());
            } catch (IllegalArgumentException e) {
                throw new ConfigException(where, "must be \"X\", \"Y\", \"Z\" or [x, y, z], got \"" + v.asText()
                        + "\"");
            }
        }
        if (!v.isArray() || v.size() != 3) {
            throw new ConfigException(where, "must be \"X\", \"Y\", \"Z\" or [x, y, z], got "
                    + JsonObjectReader.describe(v));
        }
        double[] c = new double[3];
        for (int i = 0; i < 3; i++) {
            if (!v.get(i).isNumber() || !Double.isFinite(v.get(i).asDouble())) {
                throw new ConfigException(where, "components must be finite numbers, got "
                        + JsonObjectReader.describe(v.get(i)));
            }
            c[i] = v.get(i).asDouble();
        }
        Vec3 d = new Vec3(c[0], c[1], c[2]);
        if (Double.isInfinite(d.norm())) { // the squared length overflows: scaling down keeps the direction
            double m = Math.max(Math.abs(c[0]), Math.max(Math.abs(c[1]), Math.abs(c[2])));
            d = new Vec3(c[0] / m, c[1] / m, c[2] / m);
        }
        if (d.norm() < 1e-12) {
            throw new ConfigException(where, "must be a non-zero vector, got " + d);
        }
        return d.normalize();
    }
}
