package org.evojoint.report;

import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.io.InputFileException;
import org.evojoint.metrics.ErrorReport;

/**
 * What the report takes from a complete cell's {@code summary.json}: the best network's size and its figures on
 * the test split (docs/evolution.md lists the keys). Immutable.
 *
 * @param generations        generations run
 * @param hidden             the best network's hidden nodes
 * @param links              its links
 * @param epochs             the epochs it trained
 * @param epochBudget        the epochs its genome allowed
 * @param testMse            test MSE
 * @param testEndpoint       test mean endpoint ("Pythagorean") error, output normalised
 * @param testDistance4d     test mean 4-D quaternion distance, output normalised (for an endpoint run measured
 *                           again by the report, {@link #withDistances4d})
 * @param testEndpointRaw    the endpoint error with the output as it is
 * @param testDistance4dRaw  the 4-D distance with the output as it is
 * @param testAccuracy       the test split's validity accuracy
 * @param trainEndpoint      the training split's mean endpoint error, output normalised: beside the test split's,
 *                           whether a network is limited by what it fits or by how it generalises
 * @param evolutionSeed      the seed recorded
 * @param datasetSeed        the dataset seed recorded
 */
public record CellSummary(int generations, int hidden, int links, int epochs, int epochBudget, double testMse,
                          double testEndpoint, double testDistance4d, double testEndpointRaw,
                          double testDistance4dRaw, double testAccuracy, double trainEndpoint, long evolutionSeed,
                          long datasetSeed) {

    /** Reads the figures from the parsed {@code summary.json} of {@code file}; a missing figure is refused. */
    static CellSummary of(JsonNode s, Path file) {
        JsonNode net = s.path("network"), test = s.path("metrics").path("test");
        JsonNode train = s.path("metrics").path("train");
        return new CellSummary(integer(s, "generations", file), integer(net, "network.hidden", file),
                integer(net, "network.links", file), integer(net, "network.epochs", file),
                integer(net, "network.epochBudget", file), number(test, "metrics.test.mse", file),
                number(test, "metrics.test.meanPythagorean", file), number(test, "metrics.test.meanDistance4d", file),
                number(test, "metrics.test.meanPythagoreanRaw", file),
                number(test, "metrics.test.meanDistance4dRaw", file),
                number(test.path("confusion"), "metrics.test.confusion.accuracy", file),
                number(train, "metrics.train.meanPythagorean", file),
                longValue(s, "evolutionSeed", file), longValue(s, "datasetSeed", file));
    }

    /**
     * These figures with the test split's 4-D distances (normalised and raw) taken from {@code test}, the test
     * split measured again ({@link SweepResults}: an endpoint run's summary may record an older definition).
     */
    CellSummary withDistances4d(ErrorReport test) {
        return new CellSummary(generations, hidden, links, epochs, epochBudget, testMse, testEndpoint,
                test.meanDistance4d(), testEndpointRaw, test.meanDistance4dRaw(), testAccuracy, trainEndpoint,
                evolutionSeed, datasetSeed);
    }

    private static JsonNode field(JsonNode o, String key, Path file) {
        JsonNode v = o.get(key.substring(key.lastIndexOf('.') + 1));
        if (v == null || !v.isNumber()) {
            throw new InputFileException(file, key + ": " + (v == null ? "missing" : "must be a number, got " + v));
        }
        return v;
    }

    private static double number(JsonNode o, String key, Path file) {
        return field(o, key, file).asDouble();
    }

    private static int integer(JsonNode o, String key, Path file) {
        return field(o, key, file).asInt();
    }

    private static long longValue(JsonNode o, String key, Path file) {
        return field(o, key, file).asLong();
    }
}
