package org.evojoint.netfile;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.metrics.Metrics;
import org.evojoint.testing.Samples;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * The bundled trained nets are what their provenance says: each reproduces, on the dataset of its recorded
 * configuration, exactly the metrics recorded when it was evolved (and that samples/README.md quotes).
 */
class SampleNetsTest {

    static Stream<Path> nets() throws Exception {
        try (Stream<Path> s = Files.list(Samples.dir().resolve("nets"))) {
            List<Path> nets = s.filter(p -> p.toString().endsWith(".net.json")).sorted().toList();
            assertThat(nets).hasSizeGreaterThanOrEqualTo(3);
            return nets.stream();
        }
    }

    @ParameterizedTest
    @MethodSource("nets")
    void aSampleNetReproducesItsRecordedMetrics(Path file) {
        NetFile net = NetFile.read(file);
        JsonNode provenance = net.provenance();
        RunConfig config = ConfigReader.fromJson(provenance.get("config"));
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());

        assertThat(net.target()).isEqualTo(config.dataset().target());
        assertThat(net.limbAxis()).isEqualTo(config.limbAxis());
        for (Split s : Split.values()) {
            PatternSet set = data.split(s);
            JsonNode recorded = provenance.get("metrics").get(s.label());
            JsonNode now = ErrorReportJson.of(Metrics.evaluate(set, net.network().forward(set.inputs(), set.size()),
                    net.target(), net.limbAxis(), recorded.get("thresholdDeg").asDouble()));
            // as text: the recorded numbers were written as shortest round-trip decimals, so equal text is equal bits
            assertThat(now.toString()).as("%s, %s split", file.getFileName(), s.label())
                    .isEqualTo(recorded.toString());
        }
    }
}
