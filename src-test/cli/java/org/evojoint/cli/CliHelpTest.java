package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Help and version go to stdout and exit 0. */
class CliHelpTest {

    private static CliRun ok(String... args) {
        CliRun r = CliRun.of((Object[]) args);
        assertThat(r.exitCode()).as("exit code of %s", String.join(" ", args)).isZero();
        assertThat(r.err()).isEmpty();
        return r;
    }

    @Test
    void rootHelpListsTheCommandsAndExitCodes() {
        for (String[] args : new String[][] {{"--help"}, {"-h"}, {"help"}}) {
            assertThat(ok(args).out()).contains("Usage: evojoint", "dataset", "pca", "--version", "Exit codes:",
                    "5", "output exists");
        }
    }

    @Test
    void datasetHelpMentionsItsOptions() {
        for (String[] args : new String[][] {{"dataset", "--help"}, {"help", "dataset"}}) {
            assertThat(ok(args).out()).contains("Usage: evojoint dataset", "CONFIG.json", "--out", "--force",
                    "--seed", "--json");
        }
    }

    @Test
    void pcaHelpMentionsItsOptions() {
        for (String[] args : new String[][] {{"pca", "--help"}, {"help", "pca"}}) {
            assertThat(ok(args).out()).contains("Usage: evojoint pca", "FILE.csv", "--split", "--json",
                    "train, validation, test or all");
        }
    }

    @Test
    void versionPrintsTheProjectVersion() {
        for (String[] args : new String[][] {{"--version"}, {"-V"}}) {
            String out = ok(args).out();

            assertThat(out).containsPattern("^evojoint \\d+\\.\\d+\\.\\d+(-SNAPSHOT)?\\R").doesNotContain("${")
                    .doesNotContain("unknown").contains("Java ");
        }
    }
}
