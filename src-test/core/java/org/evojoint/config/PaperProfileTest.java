package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.testing.Samples;
import org.evojoint.training.StopMeasure;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The faithful profile (samples/paper/): each configuration is its sample's joint and dataset with the paper's
 * protocol, Table I's settings, its stopping error per pattern, and the quaternion itself as the input.
 */
class PaperProfileTest {

    @ParameterizedTest
    @CsvSource({"paper/table3-regular.json, regular-cone-20.json", "paper/table3-irregular.json, irregular-shoulder.json"})
    void aProfileIsItsSampleWithThePapersProtocol(String profile, String sample) {
        RunConfig p = ConfigReader.read(Samples.file(profile));
        RunConfig s = ConfigReader.read(Samples.file(sample));

        assertThat(p.constraint()).isEqualTo(s.constraint());
        assertThat(p.limbAxis()).isEqualTo(s.limbAxis());
        assertThat(p.dataset().inputMode()).isEqualTo(InputMode.QUATERNION);
        assertThat(p.dataset()).isEqualTo(s.dataset().toBuilder().inputMode(InputMode.QUATERNION)
                .target(TargetKind.CORRECTION).build());
        assertThat(p.training()).isEqualTo(TrainingConfig.builder().stopMeasure(StopMeasure.SSE_PER_PATTERN).build());
        assertThat(p.training().stopMeasure()).isEqualTo(StopMeasure.SSE_PER_PATTERN);
        assertThat(p.training().stopError()).isEqualTo(0.001);
        assertThat(p.training().maxEpochs()).isEqualTo(500);
        // Table I, and the GMLP of the paper's title: every forward link possible, hidden nodes undivided
        EvolutionConfig e = p.evolution();
        assertThat(e).isEqualTo(EvolutionConfig.TABLE_I);
        assertThat(e.lamarckian()).isFalse();
        assertThat(e.elitism()).isZero();
        assertThat(e.generations()).isEqualTo(50);
        assertThat(e.population()).isEqualTo(20);
        assertThat(e.maxHidden()).isEqualTo(20);
        assertThat(e.regularizationWeight()).isEqualTo(0.01);
        assertThat(e.connectivity()).isEqualTo(Connectivity.GMLP);
        assertThat(e.hiddenLayers()).isZero();
        assertThat(p.description()).contains("The paper's:", "evojoint's:");
        // the file is the paper profile's defaults with the sample's joint
        assertThat(p.dataset().inputMode()).isEqualTo(Profile.PAPER.dataset().inputMode());
        assertThat(p.training()).isEqualTo(Profile.PAPER.training());
        assertThat(p.evolution()).isEqualTo(Profile.PAPER.evolution());
    }
}
