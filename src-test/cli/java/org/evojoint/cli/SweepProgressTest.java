package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;

import org.junit.jupiter.api.Test;

import org.evojoint.evolution.Generation;
import org.evojoint.evolution.GenerationStats;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepReader;

/** The sweep's progress display: one line per cell and per generation without a terminal, one redrawn line on one. */
class SweepProgressTest {

    private static final Sweep SWEEP = Sweep.of(SweepReader.read(CliRun.sample("sweeps/tiny.json")));

    private static Generation generation(int g) {
        return new Generation(new GenerationStats(g, 0.61234, 0.5, 0.2, 0.001, 3, 30, 20, 3, 30, 20, 0.7, 0, 0),
                List.of());
    }

    @Test
    void withoutATerminalItNamesTheCellItsValuesAndTheCellsDone() {
        StringWriter w = new StringWriter();
        SweepProgress p = new SweepProgress(new PrintWriter(w), false, SWEEP);
        p.started(4, 1, 12, 3);
        p.cellStarted(SWEEP.cells().get(2), 1);
        p.generationCompleted(generation(1), null);
        p.finish();
        List<String> lines = w.toString().lines().toList();
        assertThat(lines).hasSize(3);
        assertThat(lines.get(0)).isEqualTo("sweep: 1 of 4 cells already complete");
        assertThat(lines.get(1)).isEqualTo("cell 0002 (2/4): constraint.radiusDeg=40, repeat 1, continuing at"
                + " generation 2");
        assertThat(lines.get(2)).startsWith("cell 0002 gen 2/3  best F 0.61234  (cells 1/4, 0:00 elapsed, ETA ");
    }

    @Test
    void onATerminalItRedrawsOneLine() {
        StringWriter w = new StringWriter();
        SweepProgress p = new SweepProgress(new PrintWriter(w), true, SWEEP);
        p.started(4, 0, 12, 0);
        p.cellStarted(SWEEP.cells().get(0), 0);
        p.generationCompleted(generation(0), null);
        p.cellCompleted(SWEEP.cells().get(0));
        p.finish();
        assertThat(w.toString()).startsWith("\rcells 0/4 | cell 0000 gen 0/3 | 0:00 elapsed, ETA -:--")
                .contains("\rcells 1/4 | cell 0000 gen 1/3 | ").endsWith("\n");
        assertThat(w.toString().chars().filter(c -> c == '\n')).hasSize(1); // redrawn with \r, ended once
    }

    @Test
    void labelledValuesAreShownByTheirLabelsOnBothDisplays() {
        Sweep labelled = Sweep.of(SweepReader.parse("{\"format\": \"evojoint-sweep\", \"version\": 1, \"base\":"
                + " {\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20}}, \"repeats\": 1, \"vary\": [{\"key\":"
                + " \"constraint.radiusDeg\", \"name\": \"joint\", \"labels\": [\"narrow\", \"wide\"], \"values\":"
                + " [10, 60]}]}", null));
        StringWriter term = new StringWriter(), log = new StringWriter();
        SweepProgress t = new SweepProgress(new PrintWriter(term), true, labelled);
        SweepProgress l = new SweepProgress(new PrintWriter(log), false, labelled);
        for (SweepProgress p : List.of(t, l)) {
            p.started(2, 0, 6, 0);
            p.cellStarted(labelled.cells().get(1), 0);
            p.finish();
        }
        assertThat(term.toString()).startsWith("\rcells 0/2 | cell 0001 joint=wide gen 0/50 | ");
        assertThat(log.toString()).startsWith("cell 0001 (1/2): joint=wide, repeat 1");
    }
}
