package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Recent files: kept across instances, most recent first, at most {@link RecentFiles#LIMIT}, vanished ones dropped. */
class RecentFilesTest {

    @TempDir
    Path dir;

    @Test
    void entriesPersistMostRecentFirstWithoutDuplicates() throws IOException {
        Path a = Files.writeString(dir.resolve("a.json"), "{}");
        Path b = Files.createDirectory(dir.resolve("run-b"));
        RecentFiles recent = new RecentFiles(dir.resolve("store/deeper/recent.json"));
        assertThat(recent.list()).isEmpty();

        recent.add(a);
        recent.add(b);
        recent.add(a);

        assertThat(new RecentFiles(recent.store()).list()).containsExactly(a, b);
        assertThat(Files.readString(recent.store())).contains("\"recent\"");
    }

    @Test
    void vanishedEntriesAreDroppedAndTheListIsBounded() throws IOException {
        RecentFiles recent = new RecentFiles(dir.resolve("recent.json"));
        List<Path> files = new ArrayList<>();
        for (int i = 0; i < RecentFiles.LIMIT + 3; i++) {
            files.add(Files.writeString(dir.resolve("f" + i + ".json"), "{}"));
            recent.add(files.get(i));
        }
        assertThat(recent.list()).hasSize(RecentFiles.LIMIT).first().isEqualTo(files.get(RecentFiles.LIMIT + 2));

        Files.delete(files.get(RecentFiles.LIMIT + 2));
        assertThat(recent.list()).hasSize(RecentFiles.LIMIT - 1).doesNotContain(files.get(RecentFiles.LIMIT + 2));
    }

    @Test
    void aRelativePathIsKeptAbsolute() throws IOException {
        RecentFiles recent = new RecentFiles(dir.resolve("recent.json"));
        Path here = Files.writeString(Path.of("target", "recent-files-test.json"), "{}");
        try {
            assertThat(recent.add(here)).containsExactly(here.toAbsolutePath());
        } finally {
            Files.delete(here);
        }
    }

    @Test
    void aDamagedStoreCountsAsEmptyAndIsRewritten() throws IOException {
        Path store = Files.writeString(dir.resolve("recent.json"), "{\"recent\": [");
        RecentFiles recent = new RecentFiles(store);
        assertThat(recent.list()).isEmpty();

        Path a = Files.writeString(dir.resolve("a.json"), "{}");
        recent.add(a);
        assertThat(recent.list()).containsExactly(a);
    }

    @Test
    void theDefaultStoreIsUnderTheUsersConfigurationDirectory() {
        assertThat(RecentFiles.defaultStore().toString()).endsWith("evojoint/recent.json");
    }
}
