package org.evojoint.gui.setup.view;


import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

/** The tooltips say what the docs' key tables say, for every key they list. */
class KeyHelpTest {

    /** A table row: a key (or a key within one, such as deadZone.ratio), its type, default and meaning. */
    private static final Pattern ROW =
            Pattern.compile("^\\|\\s*`([A-Za-z]+(?:\\.[A-Za-z]+)?)`\\s*\\|(.*)\\|(.*)\\|(.*)\\|\\s*$");

    @Test
    void everyKeyOfTheDocsTablesHasItsMeaning() throws Exception {
        Path docs = SetupPaneTest.samples().getParent().resolve("docs");
        String conf = Files.readString(docs.resolve("configuration.md"));
        String evo = Files.readString(docs.resolve("evolution.md"));
        Map<String, String> documented = new LinkedHashMap<>();
        rows(between(conf, "## Top level", "## `limb`"), "", documented);
        rows(between(conf, "## `limb`", "## `constraint`"), "limb.", documented);
        String constraint = between(conf, "## `constraint`", "## `dataset`");
        rows(between(constraint, "## `constraint`", "Cone ("), "constraint.", documented);
        rows(between(constraint, "Cone (", "Polygon ("), "constraint.cone.", documented);
        rows(constraint.substring(constraint.indexOf("Polygon (")), "constraint.polygon.", documented);
        rows(between(conf, "## `dataset`", "## `evolution` and"), "dataset.", documented);
        rows(between(evo, "### `evolution`", "### `training`"), "evolution.", documented);
        rows(between(evo, "### `training`", "## Run directories"), "training.", documented);
        // the top level's rows for whole sections are the sections' own tables
        documented.keySet().removeAll(java.util.Set.of("limb", "constraint", "dataset", "evolution", "training"));

        assertThat(KeyHelp.keys()).containsExactlyInAnyOrderElementsOf(documented.keySet());
        documented.forEach((k, meaning) -> assertThat(KeyHelp.of(k).meaning()).as(k).isEqualTo(meaning));
        assertThat(KeyHelp.tooltip("constraint.cone.radiusDeg"))
                .isEqualTo("constraint.radiusDeg: the cone's half-angle\nnumber, degrees, in (0, 180); default required");
        assertThatThrownBy(() -> KeyHelp.of("dataset.nope")).hasMessageContaining("dataset.nope");
    }

    private static void rows(String text, String prefix, Map<String, String> out) {
        for (String line : text.split("\n")) {
            Matcher m = ROW.matcher(line);
            if (m.matches()) {
                out.put(prefix + m.group(1), clean(m.group(4)));
            }
        }
    }

    /** The meaning as plain text: no code marks, links by their text. */
    private static String clean(String s) {
        return s.strip().replace("`", "").replace("**", "").replaceAll("\\[([^\\]]+)\\]\\([^)]+\\)", "$1");
    }

    private static String between(String text, String from, String to) {
        int i = text.indexOf(from);
        return text.substring(i, text.indexOf(to, i + from.length()));
    }
}
