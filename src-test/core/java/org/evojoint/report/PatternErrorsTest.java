package org.evojoint.report;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;

/**
 * Fig. 5's per-pattern errors apply a net as its file says, dead zone included: their means are the test metrics
 * the run recorded (which evojoint eval prints), not those of the net without its zone.
 */
class PatternErrorsTest {

    @Test
    void aNetWithADeadZoneHasItApplied() {
        NetFile net = NetFile.read(Samples.file("nets/regular-cone-20.net.json"));
        RunConfig config = ConfigReader.read(Samples.file(Samples.REGULAR));
        PatternSet test = DatasetGenerator.generate(config.joint(), config.dataset()).test();
        JsonNode recorded = net.provenance().path("metrics").path("test");
        assertThat(net.deadZone()).isNotEqualTo(DeadZone.NONE);

        PatternErrors zoned = PatternErrors.of(net, test, config.constraint().center());
        PatternErrors plain = PatternErrors.of(net.withDeadZone(DeadZone.NONE), test, config.constraint().center());

        assertThat(mean(zoned.endpoint())).isCloseTo(recorded.path("meanPythagorean").asDouble(),
                org.assertj.core.api.Assertions.within(1e-15));
        assertThat(zoned.overall().meanPythagorean()).isEqualTo(recorded.path("meanPythagorean").asDouble());
        assertThat(plain.overall().meanPythagorean()).isNotEqualTo(zoned.overall().meanPythagorean());
    }

    private static double mean(double[] v) {
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s / v.length;
    }
}
