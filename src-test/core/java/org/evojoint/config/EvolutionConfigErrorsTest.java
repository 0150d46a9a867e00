package org.evojoint.config;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.util.stream.Stream;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Unusable evolution and training values are {@link ConfigException}s that name the dotted key. */
class EvolutionConfigErrorsTest {

    private static String with(String evolution, String training) {
        return "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}, \"evolution\": {" + evolution + "},"
                + " \"training\": {" + training + "}}";
    }

    private static Arguments evo(String members, String key, String fragment) {
        return Arguments.of(with(members, ""), key, fragment);
    }

    private static Arguments train(String members, String key, String fragment) {
        return Arguments.of(with("", members), key, fragment);
    }

    static Stream<Arguments> badConfigs() {
        return Stream.of(
                evo("\"population\": 1", "evolution.population", "got 1"),
                evo("\"population\": 6, \"elitism\": 6", "evolution.elitism", "[0, 5], got 6"),
                evo("\"population\": 6, \"elitism\": -1", "evolution.elitism", "got -1"),
                evo("\"population\": 4, \"tournamentSize\": 5", "evolution.tournamentSize", "[1, 4], got 5"),
                evo("\"tournamentSize\": 0", "evolution.tournamentSize", "got 0"),
                evo("\"winProbability\": 0", "evolution.winProbability", "greater than 0"),
                evo("\"winProbability\": 1.01", "evolution.winProbability", "got 1.01"),
                evo("\"mutationRate\": 2", "evolution.mutationRate", "[0, 1], got 2"),
                evo("\"mutationRate\": \"auto\"", "evolution.mutationRate", "must be a number"),
                evo("\"crossoverRate\": 1.5", "evolution.crossoverRate", "got 1.5"),
                evo("\"initialDensity\": -0.1", "evolution.initialDensity", "got -0.1"),
                evo("\"regularizationWeight\": 1.5", "evolution.regularizationWeight", "got 1.5"),
                evo("\"generations\": 0", "evolution.generations", "got 0"),
                evo("\"maxHidden\": -1", "evolution.maxHidden", "got -1"),
                evo("\"hiddenLayers\": 31", "evolution.hiddenLayers", "[0, 30], got 31"),
                evo("\"maxHidden\": 5, \"hiddenLayers\": 6", "evolution.hiddenLayers", "[0, 5], got 6"),
                evo("\"hiddenLayers\": -1", "evolution.hiddenLayers", "got -1"),
                evo("\"epochBits\": 0", "evolution.epochBits", "got 0"),
                evo("\"epochBits\": 21", "evolution.epochBits", "got 21"),
                evo("\"connectivity\": \"full\"", "evolution.connectivity", "\"full\""),
                evo("\"evolveLinks\": \"yes\"", "evolution.evolveLinks", "true or false"),
                evo("\"activations\": [\"logistic\", \"relu\"]", "evolution.activations[1]", "\"relu\""),
                evo("\"activations\": [\"tanh\", \"identity\", \"tanh\"]", "evolution.activations[2]", "repeats \"tanh\""),
                evo("\"activations\": []", "evolution.activations", "non-empty"),
                evo("\"activations\": \"tanh\"", "evolution.activations", "array"),
                evo("\"hiddenActivation\": \"relu\"", "evolution.hiddenActivation", "\"relu\""),
                evo("\"outputActivation\": \"softmax\"", "evolution.outputActivation", "\"softmax\""),
                evo("\"seed\": 1.5", "evolution.seed", "must be an integer"),
                evo("\"populaton\": 10", "evolution.populaton", "unknown key"),
                Arguments.of(with("\"minEpochs\": 101", "\"maxEpochs\": 100"), "evolution.minEpochs", "[0, 100], got 101"),
                train("\"etaPlus\": 1", "training.etaPlus", "greater than 1"),
                train("\"etaPlus\": 0.9", "training.etaPlus", "got 0.9"),
                train("\"etaMinus\": 1", "training.etaMinus", "strictly between 0 and 1"),
                train("\"etaMinus\": 0", "training.etaMinus", "strictly between 0 and 1"),
                train("\"minStep\": 0.2", "training.minStep", "training.initialStep"),
                train("\"initialStep\": 0.01, \"minStep\": 0.02", "training.minStep", "0.01"),
                train("\"maxStep\": 0.05", "training.maxStep", "training.initialStep"),
                train("\"initialStep\": 60", "training.maxStep", "60"),
                train("\"initialStep\": 0", "training.initialStep", "got 0"),
                train("\"algorithm\": \"rprop\"", "training.algorithm", "\"rprop\""),
                train("\"algorithm\": \"iRprop+\"", "training.algorithm", "irprop+"),
                train("\"maxEpochs\": 0", "training.maxEpochs", "got 0"),
                train("\"stopError\": -1", "training.stopError", "got -1"),
                train("\"stopMeasure\": \"rmse\"", "training.stopMeasure", "\"rmse\""),
                train("\"weightInit\": \"xavier\"", "training.weightInit", "\"xavier\""),
                train("\"initRange\": -1", "training.initRange", "got -1"),
                train("\"learningRate\": 0.1", "training.learningRate", "unknown key"));
    }

    @ParameterizedTest(name = "[{index}] {1}: {2}")
    @MethodSource("badConfigs")
    void badValueNamesItsKey(String json, String key, String fragment) {
        ConfigException e = catchThrowableOfType(ConfigException.class, () -> ConfigReader.parse(json));

        assertThat(e).as("no exception for %s", json).isNotNull();
        assertThat(e.key()).isEqualTo(key);
        assertThat(e.getMessage()).startsWith(key + ": ").contains(fragment).doesNotContain("\n");
    }
}
