package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.training.StopMeasure;

/** A configuration's profile: the defaults of the keys a file leaves out, and nothing else. */
class ProfileTest {

    private static final String CONE = "\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}";

    @Test
    void thePaperProfileIsTableOneAndChangesNothingElse() {
        RunConfig evojoint = ConfigReader.parse("{" + CONE + "}");
        RunConfig paper = ConfigReader.parse("{\"profile\": \"paper\", " + CONE + "}");
        assertThat(ConfigReader.parse("{\"profile\": \"evojoint\", " + CONE + "}")).isEqualTo(evojoint);
        assertThat(evojoint.dataset().inputMode()).isEqualTo(InputMode.DIRECTION);
        assertThat(evojoint.training().stopMeasure()).isEqualTo(StopMeasure.SSE);
        assertThat(paper.dataset().inputMode()).isEqualTo(InputMode.QUATERNION);
        assertThat(paper.training().stopMeasure()).isEqualTo(StopMeasure.SSE_PER_PATTERN);
        assertThat(evojoint.evolution().lamarckian()).isTrue();
        assertThat(evojoint.evolution().elitism()).isEqualTo(1);
        assertThat(paper.evolution().lamarckian()).isFalse();
        assertThat(paper.evolution().elitism()).isZero();
        assertThat(evojoint.dataset().target()).isEqualTo(TargetKind.ENDPOINT);
        assertThat(paper.dataset().target()).isEqualTo(TargetKind.CORRECTION);
        assertThat(evojoint.evolution().maxHidden()).isEqualTo(30);
        assertThat(paper.evolution().maxHidden()).isEqualTo(20);
        RunConfig back = paper.toBuilder().dataset(d -> d.inputMode(InputMode.DIRECTION).target(TargetKind.ENDPOINT))
                .training(t -> t.stopMeasure(StopMeasure.SSE))
                .evolution(e -> e.lamarckian(true).elitism(1).maxHidden(30)).build();
        assertThat(back).isEqualTo(evojoint);
    }

    @Test
    void keysTheFileGivesWinOverTheProfile() {
        RunConfig c = ConfigReader.parse("{\"profile\": \"paper\", " + CONE + ", \"dataset\": {\"inputMode\":"
                + " \"swing\"}, \"training\": {\"maxEpochs\": 30}}");
        assertThat(c.dataset().inputMode()).isEqualTo(InputMode.SWING);
        assertThat(c.training().stopMeasure()).isEqualTo(StopMeasure.SSE_PER_PATTERN);
        assertThat(c.training().maxEpochs()).isEqualTo(30);
    }

    @Test
    void aResolvedConfigurationReadsBackTheSameWithoutItsProfile() {
        RunConfig paper = ConfigReader.parse("{\"profile\": \"paper\", " + CONE + "}");
        String written = ConfigWriter.toJson(paper).toString();
        assertThat(written).doesNotContain("profile");
        assertThat(ConfigReader.parse(written)).isEqualTo(paper);
        assertThat(ConfigReader.parse(written.replaceFirst("\\{", "{\"profile\": \"paper\", "))).isEqualTo(paper);
    }

    @Test
    void anUnknownProfileIsRefusedNamingTheChoices() {
        assertThatThrownBy(() -> ConfigReader.parse("{\"profile\": \"fast\", " + CONE + "}"))
                .isInstanceOf(ConfigException.class)
                .hasMessage("profile: must be one of evojoint, paper, got \"fast\"");
    }
}
