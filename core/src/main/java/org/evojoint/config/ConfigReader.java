package org.evojoint.config;

import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.constraint.InvalidConstraintException;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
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
        top.finish();
        return new RunConfig(name, description, axis, constraint, dataset);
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
        s.finish();
        return new DatasetSpec(sampler, train, validation, test, hemisphere, target,
                Double.isNaN(share) ? OptionalDouble.empty() : OptionalDouble.of(share), seed);
    }
}
