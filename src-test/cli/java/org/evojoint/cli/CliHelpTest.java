package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

import picocli.CommandLine;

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

    /**
     * Descriptions flow as paragraphs at 80 columns: picocli wraps each description element as a paragraph, so an
     * element that ends mid-sentence shows as a short line followed by a word that would have fitted on it.
     */
    @Test
    void everyCommandsHelpFlowsAsParagraphsAt80Columns() {
        CommandLine root = Cli.create(new PrintWriter(new StringWriter()), new PrintWriter(new StringWriter()));
        List<CommandLine> commands = new ArrayList<>(List.of(root));
        commands.addAll(root.getSubcommands().values());
        for (CommandLine c : commands) {
            c.getCommandSpec().usageMessage().autoWidth(false).width(80);
            String name = c.getCommandSpec().qualifiedName();
            List<String> lines = c.getHelp().description().lines().toList();
            assertThat(lines).as(name).isNotEmpty();
            for (int i = 0; i + 1 < lines.size(); i++) {
                String line = lines.get(i), next = lines.get(i + 1).stripLeading();
                // picocli also breaks after the dot of a key such as training.hidden: no sentence starts lowercase
                assertThat(line.endsWith(".") && !next.isEmpty() && Character.isLowerCase(next.charAt(0)))
                        .as("%s: \"%s\" is broken before \"%s\"", name, line, next).isFalse();
                if (line.isBlank() || line.startsWith(" ") || next.isEmpty() || line.matches(".*[.:)]$")) { // examples are indented
                    continue;
                }
                String word = next.split(" ", 2)[0];
                assertThat(line.length() + 1 + word.length()).as("%s: line \"%s\" is cut before \"%s\"", name, line,
                        word).isGreaterThanOrEqualTo(80);
            }
            String[] args = c == root ? new String[] {"--help"} : new String[] {name.substring("evojoint ".length()),
                "--help"};
            for (String line : ok(args).out().lines().toList()) {
                assertThat(line.length()).as("%s --help: %s", name, line).isLessThanOrEqualTo(80);
            }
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
