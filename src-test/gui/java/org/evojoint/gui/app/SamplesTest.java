package org.evojoint.gui.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;

import org.evojoint.config.ConfigReader;
import org.junit.jupiter.api.Test;

/** File, New from sample offers the project's configurations, and each one reads as the CLI reads it. */
class SamplesTest {

    @Test
    void theProjectsSamplesAreFoundFromTheCodeLocation() {
        assertThat(Samples.projectDirectory()).isPresent();
        assertThat(Samples.find()).extracting(p -> p.getFileName().toString())
                .containsExactly("irregular-shoulder-3-layers.json", "irregular-shoulder.json", "regular-cone-20.json");
    }

    @Test
    void everySampleIsAValidConfiguration() {
        for (Path p : Samples.find()) {
            assertThat(ConfigReader.read(p).name()).isEqualTo(p.getFileName().toString().replace(".json", ""));
        }
    }

    @Test
    void theBundledCopiesAreOnTheClassPath() {
        assertThat(Samples.class.getResource("/org/evojoint/gui/samples/regular-cone-20.json")).isNotNull();
    }

    @Test
    void eachKindIsToldByItsContent() {
        Path root = Samples.projectDirectory().orElseThrow();
        assertThat(FileKind.of(root.resolve("samples/regular-cone-20.json"))).isEqualTo(FileKind.CONFIGURATION);
        assertThat(FileKind.of(root.resolve("samples/nets/regular-cone-20.net.json"))).isEqualTo(FileKind.NET);
    }
}
