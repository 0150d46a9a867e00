package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.evolution.RunControl;
import org.evojoint.io.Json;
import org.evojoint.sweep.Shard;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepListener;
import org.evojoint.sweep.SweepReader;
import org.evojoint.sweep.SweepRun;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The report measures an endpoint run's 4-D distances again on its net and regenerated test split, so that a
 * summary written when the 4-D distance of an endpoint net was to its target {@code (0, b)} (equal to the endpoint
 * error) reads as the others do; the other figures are the summary's.
 */
class SweepResultsRemeasureTest {

    static final String SWEEP = """
            {"format": "evojoint-sweep", "version": 1, "name": "remeasure",
             "base": {"constraint": {"type": "cone", "radiusDeg": 30},
                      "dataset": {"train": 60, "validation": 30, "test": 40},
                      "evolution": {"population": 4, "generations": 2, "maxHidden": 3}, "training": {"maxEpochs": 20}},
             "vary": [{"key": "dataset.target", "values": ["endpoint", "correction"]}],
             "repeats": 1, "seed": 9}
            """;

    @TempDir
    static Path tmp;
    static Path dir;

    @BeforeAll
    static void runSweep() throws Exception {
        dir = tmp.resolve("sweep");
        SweepRun.run(Sweep.of(SweepReader.parse(SWEEP, null)), dir, Shard.ALL, 1, false, SweepListener.NONE,
                new RunControl());
    }

    static JsonNode test(String cell) {
        return Json.readTree(dir.resolve("cells").resolve(cell).resolve("summary.json")).path("metrics").path("test");
    }

    @Test
    void anEndpointSummaryWithTheOlderDistanceReadsAsMeasuredNow() throws Exception {
        JsonNode recorded = test("0000"), correction = test("0001");
        double d4 = recorded.path("meanDistance4d").asDouble(), d4Raw = recorded.path("meanDistance4dRaw").asDouble();
        double endpoint = recorded.path("meanPythagorean").asDouble();
        // today's runs record distances between corrections: for errors this small about half the endpoint error
        assertThat(d4).isPositive().isBetween(0.3 * endpoint, 0.75 * endpoint);

        Path summary = dir.resolve("cells/0000/summary.json"), other = dir.resolve("cells/0001/summary.json");
        ObjectNode old = (ObjectNode) Json.readTree(summary), changed = (ObjectNode) Json.readTree(other);
        ((ObjectNode) old.path("metrics").path("test")).put("meanDistance4d", endpoint).put("meanDistance4dRaw", 7.0);
        ((ObjectNode) changed.path("metrics").path("test")).put("meanDistance4d", 5.0);
        Files.writeString(summary, Json.write(old));
        Files.writeString(other, Json.write(changed));

        SweepResults r = SweepResults.read(dir);

        CellSummary e = r.cells().get(0).summary(), c = r.cells().get(1).summary();
        assertThat(e.testDistance4d()).isEqualTo(d4);
        assertThat(e.testDistance4dRaw()).isEqualTo(d4Raw);
        assertThat(e.testEndpoint()).isEqualTo(endpoint);
        assertThat(e.testMse()).isCloseTo(recorded.path("mse").asDouble(), within(0.0));
        // a correction run's summary is read as it is: its 4-D distance was always between corrections
        assertThat(c.testDistance4d()).isEqualTo(5.0);
        assertThat(c.testEndpoint()).isEqualTo(correction.path("meanPythagorean").asDouble());
    }
}
