package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import org.evojoint.network.Activation;
import org.evojoint.training.RpropVariant;
import org.evojoint.training.StopMeasure;
import org.evojoint.training.WeightInit;
import org.junit.jupiter.api.Test;

/**
 * The evolution and training sections default to the paper's Table I and the RPROP literature, except where
 * evojoint's profile departs from them (inheritance); the paper profile is Table I.
 */
class EvolutionConfigDefaultsTest {

    private static final RunConfig MINIMAL = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30}}");

    @Test
    void evolutionDefaultsAreTableOneWithLamarckianInheritanceAndThirtyHiddenNodes() {
        EvolutionConfig e = MINIMAL.evolution();

        assertThat(e.maxHidden()).as("evojoint's: Table I's 20, and room for 10 more").isEqualTo(30);
        assertThat(e.generations()).isEqualTo(50);
        assertThat(e.population()).isEqualTo(20);
        assertThat(e.regularizationWeight()).isEqualTo(0.01);
        assertThat(e.evolveLinks()).isTrue();
        assertThat(e.evolveHidden()).isTrue();
        assertThat(e.evolveEpochs()).isTrue();
        assertThat(e.evolveInitialStep()).as("Table I fixes the learning rate").isFalse();
        assertThat(e.evolveActivations()).isFalse();
        assertThat(e.evolveTemplates()).isFalse();
        assertThat(e.hiddenActivation()).isEqualTo(Activation.LOGISTIC);
        assertThat(e.outputActivation()).isEqualTo(Activation.IDENTITY);
        assertThat(e.connectivity()).isEqualTo(Connectivity.GMLP);
        assertThat(e.hiddenLayers()).as("undivided: every hidden node may feed every later one").isZero();
        // binary tournament, two-point crossover, bit flips (as in the paper); evojoint's Lamarckian inheritance
        // with one elite (issue 9's ablations, docs/family.md)
        assertThat(e.tournamentSize()).isEqualTo(2);
        assertThat(e.winProbability()).isEqualTo(1.0);
        assertThat(e.elitism()).isEqualTo(1);
        assertThat(e.lamarckian()).isTrue();
        assertThat(e.mutationRate()).as("1 / genome length").isEmpty();
        assertThat(e.activations()).containsExactly(Activation.LOGISTIC, Activation.TANH, Activation.IDENTITY);
        assertThat(e.minEpochs()).isEqualTo(1);
        assertThat(e.epochBits()).isEqualTo(9);
        assertThat(e).isEqualTo(EvolutionConfig.DEFAULT);
    }

    @Test
    void thePaperProfileIsTableOneWithDarwinianInheritanceAndNoElitism() {
        EvolutionConfig e = ConfigReader.parse("{\"profile\": \"paper\", \"constraint\": {\"type\": \"cone\","
                + " \"radiusDeg\": 30}}").evolution();

        assertThat(e).isEqualTo(EvolutionConfig.TABLE_I);
        assertThat(e.elitism()).isZero();
        assertThat(e.lamarckian()).isFalse();
        assertThat(e.maxHidden()).isEqualTo(20);
        assertThat(e.toBuilder().elitism(1).lamarckian(true).maxHidden(30).build()).isEqualTo(EvolutionConfig.DEFAULT);
    }

    @Test
    void trainingDefaultsAreTableOneAndTheRpropLiterature() {
        TrainingConfig t = MINIMAL.training();

        assertThat(t.rprop().variant()).isEqualTo(RpropVariant.IRPROP_PLUS);
        assertThat(t.rprop().initialStep()).isEqualTo(0.1);
        assertThat(t.rprop().etaPlus()).isEqualTo(1.2);
        assertThat(t.rprop().etaMinus()).isEqualTo(0.5);
        assertThat(t.rprop().minStep()).isEqualTo(1e-6);
        assertThat(t.rprop().maxStep()).isEqualTo(50.0);
        assertThat(t.stopError()).isEqualTo(0.001);
        assertThat(t.maxEpochs()).isEqualTo(500);
        assertThat(t.stopMeasure()).isEqualTo(StopMeasure.SSE);
        assertThat(t.weightInit()).isEqualTo(WeightInit.UNIFORM);
        assertThat(t).isEqualTo(TrainingConfig.DEFAULT);
    }

    @Test
    void minEpochsIsCappedByASmallEpochLimit() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"training\": {\"maxEpochs\": 1}}");

        assertThat(c.evolution().minEpochs()).isEqualTo(1);
    }

    @Test
    void explicitValuesAreRead() {
        RunConfig c = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
                + " \"evolution\": {\"population\": 8, \"tournamentSize\": 8, \"elitism\": 7, \"winProbability\": 0.75,"
                + " \"activations\": [\"tanh\", \"logistic\"], \"mutationRate\": 0.02, \"connectivity\": \"layered\","
                + " \"minEpochs\": 30, \"seed\": -3},"
                + " \"training\": {\"algorithm\": \"rprop-\", \"maxEpochs\": 30, \"minStep\": 0.1, \"maxStep\": 0.1,"
                + " \"stopMeasure\": \"sse-per-pattern\", \"weightInit\": \"fan-in\", \"stopError\": 0}}");

        EvolutionConfig e = c.evolution();
        assertThat(List.of(e.population(), e.tournamentSize(), e.elitism(), e.minEpochs())).containsExactly(8, 8, 7, 30);
        assertThat(e.winProbability()).isEqualTo(0.75);
        assertThat(e.activations()).containsExactly(Activation.TANH, Activation.LOGISTIC);
        assertThat(e.mutationRate()).hasValue(0.02);
        assertThat(e.layered()).isTrue();
        assertThat(e.seed()).isEqualTo(-3);
        assertThat(c.training().rprop().variant()).isEqualTo(RpropVariant.RPROP_MINUS);
        assertThat(c.training().rprop().minStep()).isEqualTo(0.1);
        assertThat(c.training().stopMeasure()).isEqualTo(StopMeasure.SSE_PER_PATTERN);
        assertThat(c.training().weightInit()).isEqualTo(WeightInit.FAN_IN);
        assertThat(c.training().stopError()).isZero();
    }
}
