package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.OptionalDouble;

import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/** What a configuration gets when it leaves keys out. */
class ConfigDefaultsTest {

    @Test
    void minimalConeConfigGetsEveryDefault() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}}");

        assertThat(c.name()).isEmpty();
        assertThat(c.description()).isEmpty();
        assertThat(c.limbAxis()).isEqualTo(Vec3.Y);
        assertThat(c.constraint()).isEqualTo(new ConstraintConfig.Cone(Vec3.Y, 30));
        assertThat(c.dataset()).isEqualTo(new DatasetSpec(new SamplerSpec.Swing(), 1000, 500, 1000,
                HemisphereMode.AS_SAMPLED, TargetKind.ENDPOINT, OptionalDouble.empty(), 1, InputMode.DIRECTION));
        assertThat(c.dataset().target()).as("evojoint's, issue 9").isEqualTo(TargetKind.ENDPOINT);
    }

    @Test
    void coneCentreDefaultsToTheLimbAxis() {
        RunConfig c = ConfigReader.parse(
                "{\"limb\": {\"axis\": [0, 0, -2]}, \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 45}}");

        assertThat(c.limbAxis()).isEqualTo(new Vec3(0, 0, -1));
        assertThat(c.constraint().center()).isEqualTo(new Vec3(0, 0, -1));
    }

    @Test
    void emptyDatasetSectionMeansDefaults() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}, \"dataset\": {}}");

        assertThat(c.dataset().train()).isEqualTo(1000);
        assertThat(c.dataset().validation()).isEqualTo(500);
        assertThat(c.dataset().test()).isEqualTo(1000);
        assertThat(c.dataset().seed()).isEqualTo(1);
    }

    @Test
    void nullMeansAbsent() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"invalidShare\": null, \"seed\": null}}");

        assertThat(c.dataset().invalidShare()).isEmpty();
        assertThat(c.dataset().seed()).isEqualTo(1);
    }

    @Test
    void swingTwistWithoutRangeTwistsAllTheWay() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"sampler\": \"swing-twist\"}}");

        assertThat(c.dataset().sampler()).isEqualTo(new SamplerSpec.SwingTwist(-180, 180));
    }

    @Test
    void paperSamplerSwingsUpToTwiceTheRadiusUnlessTold() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"sampler\": \"paper\"}}");
        RunConfig wide = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"sampler\": \"paper\", \"swingSpan\": 3.5}}");

        assertThat(c.dataset().sampler()).isEqualTo(new SamplerSpec.Paper(2));
        assertThat(wide.dataset().sampler()).isEqualTo(new SamplerSpec.Paper(3.5));
    }

    @Test
    void explicitValuesOverrideDefaults() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"sampler\": \"swing-twist\", \"twistRangeDeg\": [-45, 90.5], \"train\": 7,"
                + " \"validation\": 0, \"test\": 3, \"hemisphere\": \"both\", \"target\": \"corrected\","
                + " \"invalidShare\": 0.25, \"seed\": -9007199254740993, \"inputMode\": \"quaternion\"}}");

        assertThat(c.dataset()).isEqualTo(new DatasetSpec(new SamplerSpec.SwingTwist(-45, 90.5), 7, 0, 3,
                HemisphereMode.BOTH, TargetKind.CORRECTED, OptionalDouble.of(0.25), -9007199254740993L,
                InputMode.QUATERNION));
        assertThat(ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}}").dataset()
                .inputMode()).as("the default for new nets").isEqualTo(InputMode.DIRECTION);
    }

    @Test
    void theTargetHemisphereIsReadAndWrittenOnlyWhenNotTheDefault() {
        // a correction's second quaternion (an endpoint, the default target, has none)
        String cone = "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}, \"dataset\": {\"target\": \"correction\"";
        RunConfig plain = ConfigReader.parse(cone + "}}");
        RunConfig input = ConfigReader.parse(cone + ", \"targetHemisphere\": \"input\"}}");
        RunConfig canonical = ConfigReader.parse(cone + ", \"targetHemisphere\": \"canonical\"}}");

        assertThat(plain.dataset().targetHemisphere()).isEqualTo(TargetHemisphere.INPUT);
        assertThat(input).isEqualTo(plain);
        assertThat(canonical.dataset()).isEqualTo(plain.dataset().toBuilder()
                .targetHemisphere(TargetHemisphere.CANONICAL).build());
        // the default is not spelled out, so resolved configurations written before the key are written so still
        assertThat(ConfigWriter.toJsonString(input)).doesNotContain("targetHemisphere")
                .isEqualTo(ConfigWriter.toJsonString(plain));
        assertThat(ConfigWriter.toJson(canonical).get("dataset").get("targetHemisphere").asText())
                .isEqualTo("canonical");
        assertThat(ConfigReader.parse(ConfigWriter.toJsonString(canonical))).isEqualTo(canonical);
    }

    @Test
    void integralDoublesAreAcceptedAsCounts() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"dataset\": {\"train\": 1e3, \"test\": 20.0}}");

        assertThat(c.dataset().train()).isEqualTo(1000);
        assertThat(c.dataset().test()).isEqualTo(20);
    }
}
