package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;

import org.evojoint.evolution.RunControl;
import org.evojoint.sweep.Shard;
import org.evojoint.sweep.Sweep;
import org.evojoint.sweep.SweepListener;
import org.evojoint.sweep.SweepReader;
import org.evojoint.sweep.SweepRun;
import org.evojoint.testing.Samples;

/** The fixture of the family tables' tests: samples/sweeps/tiny-family.json run and reported, and a rounded check. */
final class TinyFamily {

    private TinyFamily() {
    }

    /** Runs the tiny family sweep into {@code dir} (one thread) and builds its report. */
    static Report runAndReport(Path dir) throws Exception {
        SweepRun.run(Sweep.of(SweepReader.read(Samples.file("sweeps/tiny-family.json"))), dir, Shard.ALL, 1, false,
                SweepListener.NONE, new RunControl());
        return ReportBuilder.build(SweepResults.read(dir), 0);
    }

    /** Cell ({@code row}, {@code column}) of {@code t} is {@code expected}, to the table's 4 significant digits. */
    static void check(Table t, int row, String column, double expected) {
        double v = ReportBuilderTest.number(t, row, column);
        assertThat(v).as(column + " of row " + row).isCloseTo(expected, within(Math.abs(expected) * 1e-3 + 1e-12));
    }
}
