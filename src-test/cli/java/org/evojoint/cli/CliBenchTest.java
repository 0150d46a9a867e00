package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.EvolutionConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;

/**
 * {@code evojoint bench}: the batch and latency parts report what they measured against the targets, as ratios
 * to the exact correction of the bundled sample net's 16-vertex polygon; bad parts are refused.
 */
class CliBenchTest {

    @Test
    void batchAndQueryReportRatiosToTheExactCorrection() throws Exception {
        CliRun r = CliRun.of("bench", "--only", "batch,query", "--repetitions", "1", "--json");

        assertThat(r.exitCode()).as(r.err()).isEqualTo(ExitCodes.OK);
        JsonNode j = Json.parse(r.out());
        assertThat(j.has("training")).isFalse();
        assertThat(j.has("evolution")).isFalse();
        JsonNode batch = j.get("batch");
        assertThat(batch.get("network").asText()).isEqualTo(BenchCommand.SAMPLE_NET);
        assertThat(batch.get("constraint").asText()).isEqualTo("16-vertex polygon");
        assertThat(batch.get("targetPerSecond").asDouble()).isEqualTo(1e7);
        assertThat(batch.get("targetRatio").asDouble()).isEqualTo(4);
        for (String kind : new String[] {"uniform", "swings"}) {
            JsonNode k = batch.get(kind);
            assertThat(k.get("networkPerSecond").asDouble()).isPositive();
            assertThat(k.get("exactPerSecond").asDouble()).isPositive();
            assertThat(k.get("ratio").asDouble())
                    .isEqualTo(k.get("networkPerSecond").asDouble() / k.get("exactPerSecond").asDouble());
        }
        JsonNode query = j.get("query");
        double exact = query.get("exactNanos").asDouble();
        assertThat(exact).isPositive();
        JsonNode nets = query.get("networks");
        assertThat(nets).hasSize(3);
        int sampleLinks = NetFile.read(CliRun.sample("nets/irregular-shoulder.net.json"))
                .network().topology().linkCount();
        assertThat(nets.get(0).get("links").asInt()).isEqualTo(sampleLinks);
        assertThat(nets.get(1).get("links").asInt()).isEqualTo(372);
        assertThat(nets.get(2).get("links").asInt()).isEqualTo(160);
        assertThat(nets.get(0).get("targetRatio").asDouble()).isEqualTo(1);
        assertThat(nets.get(1).get("targetRatio").asDouble()).isEqualTo(1);
        assertThat(nets.get(2).get("targetRatio").asDouble()).isEqualTo(0.5);
        for (JsonNode n : nets) {
            assertThat(n.get("ratio").asDouble()).isEqualTo(n.get("nanos").asDouble() / exact);
        }
        assertThat(query.get("exactStarPolygonNanos").size()).isEqualTo(3);
    }

    @Test
    void anUnknownPartIsAUsageError() {
        CliRun r = CliRun.of("bench", "--only", "latency");

        assertThat(r.exitCode()).isEqualTo(ExitCodes.USAGE);
        assertThat(r.err()).contains("--only takes training, batch, query, evolution, got 'latency'");
        assertThat(r.out()).isEmpty();
    }

    /** Part (d) evolves the regular sample twice: in the paper's profile (the target's) and as bundled. */
    @Test
    void theEvolutionPartsConfigurationsAreTheRegularSampleInBothProfiles() {
        RunConfig paper = ConfigReader.parse(BenchCommand.resource(BenchCommand.PAPER_REGULAR));
        RunConfig bundled = ConfigReader.parse(BenchCommand.resource(BenchCommand.REGULAR));

        assertThat(paper.constraint()).isEqualTo(bundled.constraint());
        assertThat(paper.limbAxis()).isEqualTo(bundled.limbAxis());
        assertThat(paper.evolution()).isEqualTo(EvolutionConfig.TABLE_I);
        assertThat(bundled.evolution()).isEqualTo(EvolutionConfig.DEFAULT);
        for (RunConfig c : new RunConfig[] {paper, bundled}) { // Table I's budget in both
            assertThat(c.evolution().generations()).isEqualTo(50);
            assertThat(c.evolution().population()).isEqualTo(20);
            assertThat(c.dataset().train()).isEqualTo(1000);
        }
        assertThat(paper.evolution().maxHidden()).isEqualTo(20);
        assertThat(bundled.evolution().maxHidden()).isEqualTo(30);
    }
}
