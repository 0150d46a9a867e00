package org.evojoint.experiment;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.evojoint.config.ConfigException;
import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.BoundaryFocus;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The sample a dead zone is calibrated on ({@code training.deadZone.validPatterns}): valid patterns only, drawn as
 * the validation split is but from a seed of their own, so the same for the same {@code dataset.seed}, unchanged by
 * the splits' sizes and disjoint from their patterns; on a 10-degree cone (under 1 % of the sampler's draws valid)
 * the zone calibrated on it leaves at least 99 % of an independent sample of valid orientations below its start,
 * whatever the thread count; a valid region the sampler cannot hit is refused in one line before training, quickly.
 */
class DeadZoneSampleTest {

    @TempDir
    Path dir;

    /** A 10-degree cone about the limb: about 0.8 % of the swing sampler's draws are valid. */
    private static final String CONE_10 = "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": %s},"
            + " \"dataset\": {\"train\": 300, \"validation\": 500, \"test\": 0, \"seed\": 11},"
            + " \"evolution\": {\"generations\": 2, \"population\": 4, \"maxHidden\": 4},"
            + " \"training\": {\"maxEpochs\": 30, \"hidden\": 4, \"deadZone\": {}}}";

    private static RunConfig cone(double radiusDeg) {
        return ConfigReader.parse(String.format(java.util.Locale.ROOT, CONE_10, radiusDeg));
    }

    @Test
    void theSampleIsValidPatternsOnlyFromASeedOfItsOwn() {
        RunConfig c = cone(10);
        Joint joint = c.joint();
        PatternSet sample = DeadZoneCalibration.validSample(joint, c.dataset(), 2000);

        assertThat(sample.size()).isEqualTo(2000);
        assertThat(sample.invalidCount()).isZero();
        for (int i = 0; i < sample.size(); i++) {
            assertThat(joint.isValid(sample.input(i))).as("pattern %d", i).isTrue();
            assertThat(sample.input(i).w()).isGreaterThanOrEqualTo(0); // as sampled: the swing sampler's w >= 0
        }
        // deterministic in dataset.seed alone: not the splits' sizes, not the training split's boundary focus
        assertThat(DeadZoneCalibration.validSample(joint, c.dataset(), 2000)).isEqualTo(sample);
        DatasetSpec other = c.dataset().toBuilder().splits(7, 3, 900)
                .boundaryFocus(new BoundaryFocus(0.5, 10)).build();
        assertThat(DeadZoneCalibration.validSample(joint, other, 2000)).isEqualTo(sample);
        assertThat(DeadZoneCalibration.validSample(joint, c.dataset().toBuilder().seed(12).build(), 2000))
                .isNotEqualTo(sample);
        // the first patterns of a larger sample are the smaller one: one stream, drawn in order
        PatternSet larger = DeadZoneCalibration.validSample(joint, c.dataset(), 2500);
        assertThat(larger.input(1999)).isEqualTo(sample.input(1999));

        // independent of the splits: none of their patterns is drawn again
        Dataset data = DatasetGenerator.generate(joint, c.dataset().toBuilder().splits(2000, 2000, 2000).build());
        Set<Quaternion> splits = new HashSet<>();
        for (Split s : Split.values()) {
            for (int i = 0; i < data.split(s).size(); i++) {
                splits.add(data.split(s).input(i));
            }
        }
        for (int i = 0; i < sample.size(); i++) {
            assertThat(splits).doesNotContain(sample.input(i));
        }
    }

    @Test
    void theCheckSampleIsValidPatternsFromAStreamApartFromTheCalibrationsAndTheSplits() {
        RunConfig c = cone(10);
        Joint joint = c.joint();
        PatternSet check = DeadZoneCalibration.checkSample(joint, c.dataset(), 3000);
        assertThat(check.size()).isEqualTo(3000);
        assertThat(check.invalidCount()).isZero();
        for (int i = 0; i < check.size(); i++) {
            assertThat(joint.isValid(check.input(i))).as("pattern %d", i).isTrue();
        }
        // deterministic in dataset.seed alone, like the calibration sample
        DatasetSpec other = c.dataset().toBuilder().splits(7, 3, 900).build();
        assertThat(DeadZoneCalibration.checkSample(joint, other, 3000)).isEqualTo(check);
        assertThat(DeadZoneCalibration.checkSample(joint, c.dataset().toBuilder().seed(12).build(), 3000))
                .isNotEqualTo(check);
        // none of its patterns is in the calibration sample or the splits
        Set<Quaternion> seen = new HashSet<>();
        PatternSet calibration = DeadZoneCalibration.validSample(joint, c.dataset(), 2000);
        for (int i = 0; i < calibration.size(); i++) {
            seen.add(calibration.input(i));
        }
        Dataset data = DatasetGenerator.generate(joint, c.dataset().toBuilder().splits(2000, 2000, 2000).build());
        for (Split s : Split.values()) {
            for (int i = 0; i < data.split(s).size(); i++) {
                seen.add(data.split(s).input(i));
            }
        }
        for (int i = 0; i < check.size(); i++) {
            assertThat(seen).doesNotContain(check.input(i));
        }
        // a valid region the sampler cannot hit gives no check sample, quickly, rather than a refusal
        RunConfig tiny = cone(0.2);
        PatternSet none = assertTimeoutPreemptively(Duration.ofSeconds(30),
                () -> DeadZoneCalibration.checkSample(tiny.joint(), tiny.dataset(), 10_000));
        assertThat(none.size()).isZero();
    }

    @Test
    void theSampleKeepsTheDatasetsHemisphere() {
        RunConfig c = cone(60);
        DatasetSpec both = c.dataset().toBuilder().hemisphere(HemisphereMode.BOTH).build();
        PatternSet sample = DeadZoneCalibration.validSample(c.joint(), both, 400);
        long negative = java.util.stream.IntStream.range(0, sample.size()).filter(i -> sample.input(i).w() < 0)
                .count();
        assertThat(negative).isBetween(120L, 280L); // about half flipped
    }

    @Test
    void onATenDegreeConeTheZoneLeaves99PercentOfAnIndependentSampleBelowItsStart() throws Exception {
        RunConfig c = cone(10);
        Dataset data = DatasetGenerator.generate(c.joint(), c.dataset());
        TrainingRun.run(c, data, null, 5, dir, false);
        NetFile net = NetFile.read(dir.resolve(TrainingRun.NET));
        DeadZone zone = net.deadZone();
        assertThat(zone.active()).isTrue();

        // an independent check: 20000 valid orientations from another seed, turned through the other correction path
        int n = 20_000;
        PatternSet check = DatasetGenerator.generate(c.joint(), c.dataset().toBuilder().splits(n, 0, 0)
                .invalidShare(0).seed(987_654_321).build()).train();
        CorrectionComparison[] cmp = new CorrectionComparison[n];
        new NetworkCorrector(net.withDeadZone(DeadZone.NONE)).compare(check.inputs(), n, cmp);
        long below = below(cmp, zone);
        // the 99.5th percentile of 2000 draws: about 99.5 % expected, with a sampling sd of about 0.17 % (the
        // run's own zone, and those the sample of seven other dataset seeds gives the same network)
        NetFile plain = net.withDeadZone(DeadZone.NONE);
        double[] shares = new double[8];
        shares[0] = (double) below / n;
        for (int seed = 1; seed < shares.length; seed++) {
            PatternSet sample = DeadZoneCalibration.validSample(c.joint(), c.dataset().toBuilder().seed(seed).build(),
                    2000);
            shares[seed] = (double) below(cmp, DeadZoneCalibration.of(plain, sample, 99.5, 2)) / n;
        }
        assertThat(shares[0]).isGreaterThanOrEqualTo(0.99);
        for (double x : shares) {
            assertThat(x).isBetween(0.985, 0.9995);
        }
        assertThat(java.util.Arrays.stream(shares).average().orElseThrow()).isGreaterThanOrEqualTo(0.99);
        // and the zone leaves them exactly alone
        new NetworkCorrector(net).compare(check.inputs(), n, cmp);
        assertThat(java.util.Arrays.stream(cmp).filter(x -> x.turnDeg() == 0).count()).isEqualTo(below);
        // which the validation split cannot do: it holds a handful of valid patterns
        assertThat(data.validation().size() - data.validation().invalidCount()).isLessThan(15);
        new NetworkCorrector(plain).compare(check.inputs(), n, cmp);
        assertThat((double) below(cmp, DeadZoneCalibration.of(plain, data.validation(), 99.5, 2)) / n)
                .isLessThan(0.99);
    }

    /** How many of the compared orientations the network turns by less than the zone's start. */
    private static long below(CorrectionComparison[] cmp, DeadZone zone) {
        return java.util.Arrays.stream(cmp).filter(x -> x.turnDeg() < zone.startDeg()).count();
    }

    @Test
    void theZoneIsTheSameForTheSameSeedWhateverTheThreadCount() throws Exception {
        RunConfig c = cone(10);
        List<NetFile> nets = new java.util.ArrayList<>();
        for (int threads : new int[] {1, 2}) {
            Path out = dir.resolve("t" + threads);
            try (EvolutionRun run = EvolutionRun.create(c, out, false)) {
                run.run(threads, EvolutionListener.NONE);
            }
            nets.add(NetFile.read(out.resolve(EvolutionRun.BEST_NET)));
        }
        assertThat(nets.get(0).deadZone().active()).isTrue();
        assertThat(nets.get(1).deadZone()).isEqualTo(nets.get(0).deadZone());
        assertThat(nets.get(1).network().parameters()).containsExactly(nets.get(0).network().parameters());
        assertThat(Files.readString(dir.resolve("t2").resolve(EvolutionRun.BEST_NET)))
                .isEqualTo(Files.readString(dir.resolve("t1").resolve(EvolutionRun.BEST_NET)));
    }

    @Test
    void aValidRegionTheSamplerCannotHitIsRefusedInOneLineBeforeTraining() {
        RunConfig c = cone(0.2); // about 3 draws in a million valid, far below one in 2000
        Dataset data = DatasetGenerator.generate(c.joint(), c.dataset());
        String expected = "training.deadZone.validPatterns: cannot draw 2000 valid patterns to calibrate the dead zone"
                + " on: only 0.00";
        ConfigException train = assertTimeoutPreemptively(Duration.ofSeconds(30), () -> catchThrowableOfType(
                ConfigException.class, () -> TrainingRun.run(c, data, null, 5, dir.resolve("t"), false)));
        assertThat(train).isNotNull();
        assertThat(train.key()).isEqualTo("training.deadZone.validPatterns");
        assertThat(train.getMessage()).startsWith(expected).contains("% of the sampler's draws are valid; lower it,"
                + " or set it to 0").doesNotContain("\n");
        assertThat(Files.exists(dir.resolve("t"))).isFalse();

        ConfigException evolve = assertTimeoutPreemptively(Duration.ofSeconds(30), () -> catchThrowableOfType(
                ConfigException.class, () -> EvolutionRun.create(c, dir.resolve("e"), false)));
        assertThat(evolve).isNotNull();
        assertThat(evolve.getMessage()).isEqualTo(train.getMessage());
        assertThat(Files.exists(dir.resolve("e").resolve(EvolutionRun.CONFIG))).isFalse();
    }
}
