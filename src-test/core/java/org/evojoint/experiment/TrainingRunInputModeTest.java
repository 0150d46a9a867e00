package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;


import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.Split;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * A run trains in the configuration's input mode and records it in the net file: with twisted training
 * orientations, swing mode trains on their swings (so the net corrects them as well as swings), and the metrics the
 * run reports are those of the net applied in that mode.
 */
class TrainingRunInputModeTest {

    @TempDir
    Path dir;

    @ParameterizedTest
    @EnumSource(InputMode.class)
    void theNetRecordsTheModeItWasTrainedIn(InputMode mode) {
        RunConfig config = ConfigReader.parse("{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"sampler\": \"swing-twist\", \"train\": 300, \"validation\": 0, \"test\": 300,"
                + " \"inputMode\": \"" + mode.label() + "\"},"
                + " \"training\": {\"maxEpochs\": 150, \"hidden\": 5}}");
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());

        TrainingSummary summary = TrainingRun.run(config, data, null, 4, dir, false);

        NetFile net = NetFile.read(dir.resolve(TrainingRun.NET));
        assertThat(net.inputMode()).isEqualTo(mode);
        double reported = summary.metrics().get(Split.TEST).meanAngularDeg();
        double again = Metrics.evaluate(net.network(), data.test(), net.target(), mode, net.limbAxis(), 1)
                .meanAngularDeg();
        assertThat(reported).isEqualTo(again);
    }
}
