package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.evojoint.config.ConfigException;
import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code training.deadZone} in runs: {@code train} and {@code evolve} write nets whose zone is the calibration of
 * their network on the valid patterns drawn for it ({@code validPatterns}, by default) or on the validation split's
 * ({@code validPatterns} 0), recomputed here through the correction path; they report the metrics of the net with
 * its zone, and with {@code validPatterns} 0 refuse a validation split without valid patterns before training;
 * without the key nothing changes.
 */
class RunDeadZoneTest {

    @TempDir
    Path dir;

    private static final String BASE = "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 30},"
            + " \"dataset\": {\"train\": 200, \"validation\": 200, \"test\": 100, \"invalidShare\": %s,"
            + " \"target\": \"correction\", \"inputMode\": \"swing\"},"
            + " \"evolution\": {\"generations\": 1, \"population\": 2, \"maxHidden\": 4},"
            + " \"training\": {\"maxEpochs\": 40, \"hidden\": 4%s}}";

    private static RunConfig config(String share, String zone) {
        return ConfigReader.parse(String.format(BASE, share, zone));
    }

    /** The zone calibrated on the turns of the valid patterns of {@code validation} as the corrector reports them. */
    private static DeadZone expected(NetFile plain, PatternSet validation, double percentile, double ratio) {
        int n = validation.size();
        CorrectionComparison[] c = new CorrectionComparison[n];
        new NetworkCorrector(plain).compare(validation.inputs(), n, c);
        double[] valid = java.util.stream.IntStream.range(0, n).filter(validation::valid)
                .mapToDouble(i -> Math.toRadians(c[i].turnDeg())).toArray();
        return DeadZone.calibrate(valid, percentile, ratio);
    }

    private static void assertSameZone(DeadZone got, DeadZone want) {
        // turns in degrees and back: equal to rounding
        assertThat(got.startDeg()).isCloseTo(want.startDeg(), org.assertj.core.api.Assertions.within(1e-12));
        assertThat(got.endDeg()).isCloseTo(want.endDeg(), org.assertj.core.api.Assertions.within(1e-12));
    }

    @Test
    void trainCalibratesTheZoneOnTheValidationSplitWithValidPatterns0() throws Exception {
        RunConfig config = config("0.5", ", \"deadZone\": {\"percentile\": 99, \"ratio\": 3, \"validPatterns\": 0}");
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());

        TrainingSummary summary = TrainingRun.run(config, data, null, 4, dir, false);

        NetFile net = NetFile.read(dir.resolve(TrainingRun.NET));
        NetFile plain = net.withDeadZone(DeadZone.NONE);
        assertThat(net.deadZone().active()).isTrue();
        assertSameZone(net.deadZone(), expected(plain, data.validation(), 99, 3));
        assertThat(Files.readString(dir.resolve(EvolutionRun.CONFIG))).contains("\"deadZone\"");
        assertThat(summary.metrics().get(Split.TEST)).isEqualTo(Metrics.evaluate(data.test(),
                net.network().forward(data.test().inputs(), data.test().size()), net.target(), net.targetHemisphere(),
                net.inputMode(), net.limbAxis(), 1, net.deadZone()));
    }

    @Test
    void evolveCalibratesItsBestNetworkOnTheSampleDrawnForIt() throws Exception {
        RunConfig config = config("0.5", ", \"deadZone\": {}");
        EvolutionResult result;
        try (EvolutionRun run = EvolutionRun.create(config, dir, false)) {
            result = run.run(1, org.evojoint.evolution.EvolutionListener.NONE);
        }
        NetFile net = NetFile.read(dir.resolve(EvolutionRun.BEST_NET));
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());
        PatternSet sample = DeadZoneCalibration.validSample(config.joint(), config.dataset(), 2000);
        NetFile plain = net.withDeadZone(DeadZone.NONE);
        assertSameZone(net.deadZone(), expected(plain, sample, 99.5, 2));
        assertThat(net.deadZone()).isNotEqualTo(DeadZoneCalibration.of(plain, data.validation(), 99.5, 2));
        assertThat(Files.readString(dir.resolve(EvolutionRun.BEST_NET))).contains("\"version\" : 4");
        assertThat(Files.readString(dir.resolve(EvolutionRun.CONFIG))).contains("\"validPatterns\" : 2000");
        // the zone leaves about 99.5 % of the valid patterns alone: about 0.5 of the split's 100 turned by more
        assertThat(result.metrics().get(Split.VALIDATION).confusion().falsePositive()).isLessThanOrEqualTo(3);
    }

    @Test
    void withoutTheKeyNothingChanges() throws Exception {
        RunConfig config = config("0.5", "");
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());
        TrainingRun.run(config, data, null, 4, dir, false);
        assertThat(NetFile.read(dir.resolve(TrainingRun.NET)).deadZone()).isEqualTo(DeadZone.NONE);
        assertThat(Files.readString(dir.resolve(TrainingRun.NET))).contains("\"version\" : 2")
                .doesNotContain("deadZone");
        assertThat(Files.readString(dir.resolve(EvolutionRun.CONFIG))).doesNotContain("deadZone");
    }

    @Test
    void withValidPatterns0AValidationSplitWithoutValidPatternsIsRefusedBeforeTraining() {
        RunConfig config = config("1", ", \"deadZone\": {\"validPatterns\": 0}");
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());
        assertThatThrownBy(() -> TrainingRun.run(config, data, null, 4, dir.resolve("t"), false))
                .isInstanceOf(ConfigException.class)
                .hasMessageStartingWith("training.deadZone: needs valid patterns in the validation split");
        assertThat(Files.exists(dir.resolve("t"))).isFalse();
        assertThatThrownBy(() -> EvolutionRun.create(config, dir.resolve("e"), false))
                .isInstanceOf(ConfigException.class);
        assertThat(Arrays.asList(dir.toFile().list())).doesNotContain("t");
    }

    @Test
    void aValidationSplitWithoutValidPatternsIsCalibratedOnTheSample() throws Exception {
        RunConfig config = config("1", ", \"deadZone\": {}");
        Dataset data = DatasetGenerator.generate(config.joint(), config.dataset());
        assertThat(data.validation().invalidCount()).isEqualTo(data.validation().size());

        TrainingRun.run(config, data, null, 4, dir, false);

        NetFile net = NetFile.read(dir.resolve(TrainingRun.NET));
        assertSameZone(net.deadZone(), expected(net.withDeadZone(DeadZone.NONE),
                DeadZoneCalibration.validSample(config.joint(), config.dataset(), 2000), 99.5, 2));
        assertThat(net.deadZone().active()).isTrue();
    }
}
