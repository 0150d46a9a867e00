package org.evojoint.sweep;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.evojoint.config.ConfigWriter;
import org.evojoint.testing.Samples;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The studies' copies in results/ are what their sweep files in samples/sweeps/ make today: the same resolved
 * sweep ({@code sweep.json}) and, for every complete cell, the same resolved configuration ({@code config.json}).
 * A changed default would otherwise change a study's sweep file silently: its later cells (a study continues from
 * its copy, scripts/results-resume.sh) would run with other settings than its earlier ones, and the sweep file
 * would no longer say how the committed results were made. Pin the old value in the sweep file instead.
 */
class StudyCopiesTest {

    static Path results() {
        return Samples.dir().getParent().resolve("results");
    }

    static Stream<String> studies() throws IOException {
        try (Stream<Path> s = Files.list(results())) {
            List<String> names = s.filter(p -> Files.isRegularFile(p.resolve(SweepRun.SWEEP_FILE)))
                    .map(p -> p.getFileName().toString()).sorted().toList();
            assertThat(names).contains("family", "ablation");
            return names.stream();
        }
    }

    @ParameterizedTest
    @MethodSource("studies")
    void aStudysSweepFileMakesItsCopysSweepAndCells(String study) throws IOException {
        Path copy = results().resolve(study);
        Sweep sweep = Sweep.of(SweepReader.read(Samples.file("sweeps/" + study + ".json")));
        assertThat(sweep.json()).as(study + ": samples/sweeps/" + study + ".json resolved against results/" + study
                + "/sweep.json").isEqualTo(Files.readString(copy.resolve(SweepRun.SWEEP_FILE)));
        int checked = 0;
        for (SweepCell c : sweep.cells()) {
            Path config = copy.resolve(c.dir()).resolve("config.json");
            if (Files.isRegularFile(config)) {
                assertThat(ConfigWriter.toJsonString(c.config())).as(study + " cell " + c.id())
                        .isEqualTo(Files.readString(config));
                checked++;
            }
        }
        assertThat(checked).as(study + ": complete cells in the copy").isPositive();
    }
}
