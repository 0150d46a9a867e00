package org.evojoint.gui.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Progress words and fractions, and the directory offered for a new run. */
class RunProgressTest {

    @TempDir
    Path tmp;

    @Test
    void anActiveRunCountsTheIndividualsOfTheGenerationInProgress() {
        RunProgress p = RunProgress.of(true, 2, 2, 5, 7, 20);
        assertThat(p.words()).isEqualTo("generation 3 of 5: 7 of 20 individuals trained");
        assertThat(p.fraction()).isEqualTo((2 + 7 / 20.0) / 5);
        assertThat(RunProgress.of(true, -1, 0, 5, 0, 20).words()).isEqualTo("0 of 5 generations completed");
    }

    @Test
    void anEndedOrOpenedRunCountsCompletedGenerations() {
        RunProgress p = RunProgress.of(false, 3, 4, 50, 20, 20);
        assertThat(p.words()).isEqualTo("4 of 50 generations completed");
        assertThat(p.fraction()).isEqualTo(4 / 50.0);
        assertThat(RunProgress.of(false, -1, 0, 0, 0, 0)).isEqualTo(new RunProgress(0, ""));
    }

    @Test
    void theTimeLeftShrinksWithTheGenerationInProgress() {
        assertThat(RunProgress.secondsLeft(5, 2, 2, 0, 20, 10)).isEqualTo(30);
        assertThat(RunProgress.secondsLeft(5, 2, 2, 5, 20, 10)).isEqualTo(27.5);
        assertThat(RunProgress.secondsLeft(5, 2, 1, 20, 20, 10)).isEqualTo(30); // generation 1 just completed
        assertThat(RunProgress.secondsLeft(5, 5, 4, 20, 20, 10)).isZero();
    }

    @Test
    void etaIsRoundedToTheSecond() {
        assertThat(RunProgress.eta(12.4)).isEqualTo("about 12 s left");
        assertThat(RunProgress.eta(185)).isEqualTo("about 3 min 05 s left");
        assertThat(RunProgress.eta(3725)).isEqualTo("about 1 h 02 min left");
    }

    @Test
    void aNewRunIsOfferedTheFirstFreeDirectoryNamedAfterItsConfiguration() throws Exception {
        assertThat(RunDirectories.suggest(tmp, "cone 20/a")).isEqualTo(tmp.resolve("cone-20-a"));
        assertThat(RunDirectories.suggest(tmp, " ")).isEqualTo(tmp.resolve("run"));
        Files.createDirectories(tmp.resolve("cone")); // empty: still free
        assertThat(RunDirectories.suggest(tmp, "cone")).isEqualTo(tmp.resolve("cone"));
        Files.writeString(tmp.resolve("cone").resolve("config.json"), "{}");
        Files.writeString(tmp.resolve("cone-2"), "a file");
        assertThat(RunDirectories.suggest(tmp, "cone")).isEqualTo(tmp.resolve("cone-3"));
    }
}
