package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.OptionalDouble;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;

/** The bundled sample configurations read to the values written in them. */
class ConfigSamplesTest {

    @Test
    void regularConeSampleReads() {
        RunConfig c = ConfigReader.read(Samples.file(Samples.REGULAR));

        assertThat(c.name()).isEqualTo("regular-cone-20");
        assertThat(c.description()).contains("20-degree cone");
        assertThat(c.limbAxis()).isEqualTo(Vec3.Y);
        assertThat(c.constraint()).isEqualTo(new ConstraintConfig.Cone(Vec3.Y, 20));
        assertThat(c.dataset().sampler()).isEqualTo(new SamplerSpec.Swing());
        assertThat(c.dataset().train()).isEqualTo(1000);
        assertThat(c.dataset().validation()).isEqualTo(500);
        assertThat(c.dataset().test()).isEqualTo(1000);
        assertThat(c.dataset().hemisphere()).isEqualTo(HemisphereMode.AS_SAMPLED);
        assertThat(c.dataset().target()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(c.dataset().invalidShare()).isEqualTo(OptionalDouble.empty());
        assertThat(c.dataset().seed()).isEqualTo(1L);
        assertThat(c.training().deadZone()).contains(DeadZoneSpec.DEFAULT);
        assertThat(c.joint().constraint()).isInstanceOf(ConeConstraint.class);
        assertThat(((ConeConstraint) c.joint().constraint()).radiusDegrees()).isCloseTo(20, within(1e-12));
    }

    @Test
    void irregularShoulderSampleReads() {
        RunConfig c = ConfigReader.read(Samples.file(Samples.IRREGULAR));

        assertThat(c.name()).isEqualTo("irregular-shoulder");
        assertThat(c.constraint()).isInstanceOf(ConstraintConfig.Polygon.class);
        ConstraintConfig.Polygon p = (ConstraintConfig.Polygon) c.constraint();
        assertThat(p.center()).isEqualTo(Vec3.Y);
        assertThat(p.vertices()).hasSize(16);
        for (Vec3 v : p.vertices()) {
            assertThat(v.norm()).isCloseTo(1, within(1e-15));
        }
        // the first vertex as written, already unit to 10 digits
        assertThat(p.vertices().get(0).x()).isCloseTo(0.984807753, within(1e-9));
        assertThat(p.vertices().get(0).y()).isCloseTo(-0.1736481777, within(1e-9));
        assertThat(p.vertices().get(0).z()).isEqualTo(0.0);
        assertThat(c.joint().constraint()).isInstanceOf(PolygonConstraint.class);
        assertThat(c.joint().constraint().contains(Vec3.Y)).isTrue();
        assertThat(c.joint().constraint().contains(Vec3.Y.negate())).isFalse();
    }

    @Test
    void threeLayerSampleIsTheIrregularOneWithADividedGenome() {
        RunConfig c = ConfigReader.read(Samples.file(Samples.IRREGULAR_3_LAYERS));
        RunConfig base = ConfigReader.read(Samples.file(Samples.IRREGULAR));

        assertThat(c.name()).isEqualTo("irregular-shoulder-3-layers");
        assertThat(c.constraint()).isEqualTo(base.constraint());
        assertThat(c.limbAxis()).isEqualTo(base.limbAxis());
        assertThat(c.dataset()).isEqualTo(base.dataset());
        assertThat(c.evolution().hiddenLayers()).isEqualTo(3);
        assertThat(c.evolution().toBuilder().seed(0).build()).isNotEqualTo(base.evolution().toBuilder().seed(0).build());
        assertThat(base.evolution().hiddenLayers()).isZero();
    }
}
