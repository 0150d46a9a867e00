package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.RunConfig;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.evolution.EvolutionProblem;
import org.evojoint.evolution.EvolutionState;
import org.evojoint.evolution.GeneticAlgorithm;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;
import org.evojoint.testing.TinyRuns;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** A checkpoint reads back to exactly the state that was written. */
class CheckpointJsonTest {

    private static final Path SOURCE = Path.of("checkpoint.json");
    private static ExecutorService pool;
    private static EvolutionProblem problem;
    private static EvolutionState state;

    @BeforeAll
    static void evolve() throws Exception {
        pool = Executors.newFixedThreadPool(2);
        RunConfig c = TinyRuns.config(41, "\"generations\": 3, \"evolveTemplates\": true, \"evolveActivations\": true,"
                + " \"evolveInitialStep\": true, \"initialDensity\": 0.7");
        problem = TinyRuns.problem(c);
        long[] t = {0};
        // an odd clock, so that the times are doubles with all their digits
        state = new GeneticAlgorithm(problem, c.evolution(), () -> t[0] += 123_456_789_013L / 7)
                .run(null, pool, EvolutionListener.NONE);
    }

    @AfterAll
    static void shutdown() {
        pool.shutdownNow();
    }

    @Test
    void roundTripIsExact() throws Exception {
        String text = Json.write(CheckpointJson.toJson(state, "abc123", "ds"));

        EvolutionState back = CheckpointJson.fromJson(Json.parse(text), problem.layout(), SOURCE);

        assertThat(TinyRuns.fingerprint(back)).isEqualTo(TinyRuns.fingerprint(state));
        assertThat(back.elapsedSeconds()).isEqualTo(state.elapsedSeconds());
        for (int g = 0; g < state.history().size(); g++) {
            assertThat(back.history().get(g)).isEqualTo(state.history().get(g));
        }
        assertThat(back.population().get(0).evaluation().topology())
                .isEqualTo(state.population().get(0).evaluation().topology());
        assertThat(Json.write(CheckpointJson.toJson(back, "abc123", "ds"))).isEqualTo(text);
        assertThat(CheckpointJson.digest(Json.parse(text))).isEqualTo("abc123");
    }

    @Test
    void theResumedGaContinuesAsIfNeverStopped() throws Exception {
        RunConfig c = TinyRuns.config(41, "\"generations\": 4, \"evolveTemplates\": true, \"evolveActivations\": true,"
                + " \"evolveInitialStep\": true, \"initialDensity\": 0.7");
        GeneticAlgorithm ga = new GeneticAlgorithm(problem, c.evolution());
        EvolutionState back = CheckpointJson.fromJson(Json.parse(Json.write(CheckpointJson.toJson(state, "", ""))),
                problem.layout(), SOURCE);

        EvolutionState fromCheckpoint = ga.next(back, pool, EvolutionListener.NONE);
        EvolutionState direct = ga.next(state, pool, EvolutionListener.NONE);

        assertThat(TinyRuns.fingerprint(fromCheckpoint)).isEqualTo(TinyRuns.fingerprint(direct));
    }

    @Test
    void damagedCheckpointsAreInputFileErrors() throws Exception {
        ObjectNode good = CheckpointJson.toJson(state, "d", "ds");

        ObjectNode wrongFormat = good.deepCopy().put("format", "something-else");
        ObjectNode shortRng = good.deepCopy();
        ((ArrayNode) shortRng.get("rngState")).remove(3);
        ObjectNode badGenome = good.deepCopy();
        ((ObjectNode) badGenome.get("population").get(0)).put("genome", "01x");
        ObjectNode wrongParams = good.deepCopy();
        ((ArrayNode) wrongParams.get("population").get(0).get("params")).add(1.0);
        ObjectNode lostHistory = good.deepCopy();
        ((ArrayNode) lostHistory.get("history")).remove(0);

        for (ObjectNode bad : new ObjectNode[] {wrongFormat, shortRng, badGenome, wrongParams, lostHistory}) {
            CheckpointJson.withChecksum(bad); // well-formed damage with a matching checksum: the reader catches it
            assertThatThrownBy(() -> CheckpointJson.fromJson(bad, problem.layout(), SOURCE))
                    .isInstanceOf(InputFileException.class).hasMessageStartingWith("checkpoint.json: unreadable");
        }
    }

    @Test
    void aWellFormedButAlteredCheckpointIsRefusedByItsChecksum() throws Exception {
        ObjectNode good = CheckpointJson.toJson(state, "d", "ds");
        ObjectNode fitter = good.deepCopy();
        ((ObjectNode) fitter.get("population").get(0)).put("fitness", 0.99);
        ObjectNode otherRng = good.deepCopy();
        ((ArrayNode) otherRng.get("rngState")).set(0, new com.fasterxml.jackson.databind.node.TextNode("12345"));
        ObjectNode noChecksum = good.deepCopy();
        noChecksum.remove("checksum");

        for (ObjectNode altered : new ObjectNode[] {fitter, otherRng, noChecksum}) {
            // each would read as a valid state: without the checksum, resuming would give another result
            assertThatThrownBy(() -> CheckpointJson.fromJson(altered, problem.layout(), SOURCE))
                    .isInstanceOf(InputFileException.class).hasMessageStartingWith("checkpoint.json: ")
                    .hasMessageContaining("checksum does not match").hasMessageNotContaining("\n");
        }
        // whitespace and key order are not content: the checksum is over the canonical form
        ObjectNode reordered = com.fasterxml.jackson.databind.node.JsonNodeFactory.instance.objectNode();
        java.util.List<String> keys = new java.util.ArrayList<>();
        good.fieldNames().forEachRemaining(keys::add);
        java.util.Collections.reverse(keys);
        keys.forEach(k -> reordered.set(k, good.get(k)));
        EvolutionState back = CheckpointJson.fromJson(Json.parse(Json.mapper().writeValueAsString(reordered)),
                problem.layout(), SOURCE);
        assertThat(TinyRuns.fingerprint(back)).isEqualTo(TinyRuns.fingerprint(state));
    }
}
