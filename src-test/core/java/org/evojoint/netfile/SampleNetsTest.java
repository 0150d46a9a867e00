package org.evojoint.netfile;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import java.util.stream.Stream;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.metrics.ErrorReport;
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
        assertThat(net.inputMode()).isEqualTo(config.dataset().inputMode()).isEqualTo(InputMode.DIRECTION);
        assertThat(net.limbAxis()).isEqualTo(config.limbAxis());
        for (Split s : Split.values()) {
            PatternSet set = data.split(s);
            JsonNode recorded = provenance.get("metrics").get(s.label());
            // applied as the file says, its dead zone included, as the run measured it
            double[][] fed = net.inputMode().fedInputs(set, net.target(), net.targetHemisphere(), net.limbAxis());
            JsonNode now = ErrorReportJson.of(Metrics.evaluate(set, net.network().forward(fed, set.size()),
                    net.target(), net.targetHemisphere(), net.inputMode(), net.limbAxis(),
                    recorded.get("thresholdDeg").asDouble(), net.deadZone()));
            // as text: the recorded numbers were written as shortest round-trip decimals, so equal text is equal bits
            assertThat(now.toString()).as("%s, %s split", file.getFileName(), s.label())
                    .isEqualTo(recorded.toString());
        }
    }

    /**
     * Issue 6, section 5: the bundled nets, evolved on pure swings, correct uniformly random rotations (with any
     * twist about the limb, on both hemispheres) within twice their error on swings, because what they are fed is
     * computed from the swing (direction mode: the limb direction of the swing, which the twist does not change);
     * fed the rotations raw, as version-1 files were, they are tens of degrees off.
     */
    @ParameterizedTest
    @MethodSource("nets")
    void aSampleNetCorrectsRandomRotationsWithTwistWithinTwiceItsSwingError(Path file) {
        NetFile net = NetFile.read(file);
        RunConfig config = ConfigReader.fromJson(net.provenance().get("config"));
        DatasetSpec d = config.dataset();
        PatternSet swings = DatasetGenerator.generate(config.joint(), d).test();
        PatternSet uniform = DatasetGenerator.generate(config.joint(), new DatasetSpec(new SamplerSpec.Uniform(), 1, 0,
                20_000, HemisphereMode.AS_SAMPLED, d.target(), OptionalDouble.empty(), 6)).test();

        ErrorReport onSwings = Metrics.evaluate(net.network(), swings, net.target(), net.inputMode(), net.limbAxis(),
                1);
        ErrorReport swingMode = Metrics.evaluate(net.network(), uniform, net.target(), net.inputMode(),
                net.limbAxis(), 1);
        ErrorReport raw = Metrics.evaluate(net.network(), uniform, net.target(), InputMode.QUATERNION,
                net.limbAxis(), 1);

        System.out.printf(java.util.Locale.ROOT, "%s: mean angular error %.3f deg on swings (test split), %.3f deg on"
                + " 20000 uniform rotations fed as the file says, %.2f deg fed raw; mean endpoint error %.4f, %.4f, %.4f%n",
                file.getFileName(), onSwings.meanAngularDeg(), swingMode.meanAngularDeg(), raw.meanAngularDeg(),
                onSwings.meanPythagorean(), swingMode.meanPythagorean(), raw.meanPythagorean());
        assertThat(swingMode.meanAngularDeg()).isLessThan(2 * onSwings.meanAngularDeg());
        assertThat(swingMode.meanPythagorean()).isLessThan(2 * onSwings.meanPythagorean());
        assertThat(raw.meanAngularDeg()).isGreaterThan(10 * onSwings.meanAngularDeg());
    }
}
