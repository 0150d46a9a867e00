package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;

import org.evojoint.evolution.Generation;
import org.evojoint.evolution.GenerationStats;
import org.junit.jupiter.api.Test;

/** The progress display reads the typed generation the engine reports. */
class ProgressTest {

    @Test
    void withoutATerminalItPrintsOneLinePerGeneration() {
        StringWriter w = new StringWriter();
        Progress p = new Progress(new PrintWriter(w), false);
        GenerationStats s = new GenerationStats(2, 0.61234, 0.5, 0.2, 0.00123, 7, 80, 300, 6.5, 70, 250, 0.7, 1.25, 9);

        p.generationStarted(2, 10);
        p.trainingEpoch(2, 0, 5, 1.0);
        p.individualEvaluated(2, 1, 20);
        p.generationCompleted(new Generation(s, List.of()), null);
        p.finish();

        assertThat(w.toString().lines().toList()).hasSize(1);
        assertThat(w.toString()).startsWith("gen 3/10  best F 0.61234  mean F 0.50000  best MSE 1.230e-03  hidden 7"
                + "  links 80  epochs 300  1.3s");
    }
}
