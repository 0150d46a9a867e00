package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.DatasetCsv;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.DeadZoneCalibration;
import org.evojoint.experiment.TrainingRun;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code calibrate} without {@code --data}: the zone of the sample {@code training.deadZone} draws, from the
 * configuration in the net's provenance, so that it gives a run's net exactly the zone the run gave it;
 * {@code --valid-patterns} sets its size; {@code --data} (or {@code --valid-patterns 0} with it) is the validation
 * split as before; contradictory options, a net without a configuration and an unreachable valid region are refused
 * in one line.
 */
class CliCalibrateSampleTest {

    @TempDir
    static Path dir;

    static Path config, zoned, plain, csv;

    private static final String CONFIG = "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": %s},"
            + " \"dataset\": {\"train\": 300, \"validation\": 300, \"test\": 50, \"seed\": 21},"
            + " \"training\": {\"maxEpochs\": 30, \"hidden\": 4%s}}";

    /** {@code train} on a 15-degree cone with {@code "deadZone": {}}, and the same without the key. */
    @BeforeAll
    static void train() {
        config = CliRun.write(dir, "zone.json", String.format(CONFIG, 15, ", \"deadZone\": {}"));
        Path none = CliRun.write(dir, "none.json", String.format(CONFIG, 15, ""));
        assertThat(CliRun.of("train", config, "--out", dir.resolve("z")).exitCode()).isZero();
        assertThat(CliRun.of("train", none, "--out", dir.resolve("p")).exitCode()).isZero();
        zoned = dir.resolve("z").resolve(TrainingRun.NET);
        plain = dir.resolve("p").resolve(TrainingRun.NET);
        csv = dir.resolve("data.csv");
        RunConfig rc = ConfigReader.read(config);
        DatasetCsv.write(DatasetGenerator.generate(rc.joint(), rc.dataset()), csv);
    }

    @Test
    void withoutDataItGivesARunsNetTheZoneTheRunGaveIt() throws Exception {
        Path out = dir.resolve("again.json");
        CliRun r = CliRun.of("calibrate", zoned, "--out", out);

        assertThat(r.exitCode()).as(r.err()).isZero();
        DeadZone run = NetFile.read(zoned).deadZone();
        assertThat(run.active()).isTrue();
        NetFile again = NetFile.read(out);
        assertThat(again.deadZone()).isEqualTo(run);
        JsonNode cal = again.provenance().get("deadZoneCalibration");
        assertThat(cal.get("drawnFrom").asText()).isEqualTo("provenance.config");
        assertThat(cal.get("datasetSeed").asLong()).isEqualTo(21);
        assertThat(cal.get("sampleSeed").asLong()).isEqualTo(DeadZoneCalibration.sampleSeed(21));
        assertThat(cal.get("validPatterns").asInt()).isEqualTo(2000);
        assertThat(cal.get("tailCap").asDouble()).isEqualTo(DeadZone.TAIL_CAP);
        assertThat(cal.has("data")).isFalse();
        assertThat(r.out()).startsWith("dead zone " + run.startDeg() + " to " + run.endDeg() + " deg (the 99.5-th"
                + " percentile of the turns of 2000 valid patterns drawn from the net's configuration (dataset.seed"
                + " 21) or 4 times their 90th, whichever is lower; times 2)");

        // a net trained without a zone gets the zone a run with "deadZone": {} would have given it
        CliRun p = CliRun.of("calibrate", plain, "--out", dir.resolve("plain-zoned.json"));
        assertThat(p.exitCode()).as(p.err()).isZero();
        RunConfig rc = ConfigReader.read(config);
        NetFile pn = NetFile.read(plain);
        assertThat(NetFile.read(dir.resolve("plain-zoned.json")).deadZone()).isEqualTo(DeadZoneCalibration.of(pn,
                DeadZoneCalibration.validSample(rc.joint(), rc.dataset(), 2000), 99.5, 2));
    }

    @Test
    void validPatternsSetsTheSamplesSizeAndDataKeepsTheValidationSplit() throws Exception {
        RunConfig rc = ConfigReader.read(config);
        NetFile net = NetFile.read(zoned).withDeadZone(DeadZone.NONE);
        CliRun small = CliRun.of("calibrate", zoned, "--out", dir.resolve("500.json"), "--valid-patterns", "500",
                "--percentile", "99", "--ratio", "3");
        assertThat(small.exitCode()).as(small.err()).isZero();
        DeadZone expected = DeadZoneCalibration.of(net, DeadZoneCalibration.validSample(rc.joint(), rc.dataset(),
                500), 99, 3);
        assertThat(NetFile.read(dir.resolve("500.json")).deadZone()).isEqualTo(expected);
        assertThat(NetFile.read(dir.resolve("500.json")).provenance().get("deadZoneCalibration").get("validPatterns")
                .asInt()).isEqualTo(500);

        DeadZone split = DeadZoneCalibration.of(net, DatasetCsv.read(csv).validation(), 99.5, 2);
        for (String[] extra : new String[][] {{}, {"--valid-patterns", "0"}}) {
            Path out = dir.resolve("split" + extra.length + ".json");
            java.util.List<Object> args = new java.util.ArrayList<>(java.util.List.of("calibrate", zoned, "--data",
                    csv, "--out", out));
            args.addAll(java.util.List.of(extra));
            CliRun r = CliRun.of(args.toArray());
            assertThat(r.exitCode()).as(r.err()).isZero();
            NetFile n = NetFile.read(out);
            assertThat(n.deadZone()).isEqualTo(split).isNotEqualTo(NetFile.read(zoned).deadZone());
            assertThat(n.provenance().get("deadZoneCalibration").get("split").asText()).isEqualTo("validation");
            assertThat(r.out()).contains("valid validation patterns or 4 times their 90th, whichever is lower;"
                    + " times 2)");
        }
    }

    @Test
    void saysWhenTheTailCapBindsAndHowManyValidPatternsTheZoneLeavesTurned() {
        // a validation split made to have a tail: 190 copies of the valid pattern the net turns least, and 10 of the
        // invalid pattern it turns most, marked valid (a net wrong on part of the valid region: this small net turns
        // its valid patterns too evenly for a tail), so that the 99.5th percentile is the largest turn, the cap (4
        // times the 90th, the least turn) binds, and those 5 % are beyond the zone's end
        NetFile net = NetFile.read(zoned).withDeadZone(DeadZone.NONE);
        Dataset data = DatasetCsv.read(csv);
        PatternSet v = data.validation();
        boolean[] all = new boolean[v.size()];
        java.util.Arrays.fill(all, true);
        double[] turns = DeadZoneCalibration.validTurns(net, PatternSet.of(v.inputs(), v.targets(), all));
        int least = -1, most = -1;
        for (int i = 0; i < v.size(); i++) {
            least = v.valid(i) && (least < 0 || turns[i] < turns[least]) ? i : least;
            most = !v.valid(i) && (most < 0 || turns[i] > turns[most]) ? i : most;
        }
        assertThat(turns[most]).isGreaterThan(2 * DeadZone.TAIL_CAP * turns[least]);
        PatternSet.Builder tailed = new PatternSet.Builder(200);
        for (int k = 0; k < 200; k++) {
            int i = k < 190 ? least : most;
            tailed.add(v.input(i).toArray(), v.target(least).toArray(), true);
        }
        java.util.Map<Split, PatternSet> splits = new java.util.EnumMap<>(Split.class);
        splits.put(Split.TRAIN, data.train());
        splits.put(Split.VALIDATION, tailed.build());
        splits.put(Split.TEST, data.test());
        Path tailCsv = dir.resolve("tail.csv");
        DatasetCsv.write(new Dataset(splits, java.util.Map.of()), tailCsv);

        CliRun r = CliRun.of("calibrate", zoned, "--data", tailCsv, "--out", dir.resolve("capped.json"));
        assertThat(r.exitCode()).as(r.err()).isZero();
        DeadZone zone = NetFile.read(dir.resolve("capped.json")).deadZone();
        assertThat(zone.startDeg()).isCloseTo(DeadZone.TAIL_CAP * Math.toDegrees(turns[least]), within(1e-9));
        assertThat(r.out()).contains(String.format(java.util.Locale.ROOT, "the cap bound: the 99.5-th percentile is"
                + " %.3f deg, %.1f times the 90th (%.3f deg); 5.00 %% of the valid patterns are turned by more than the"
                + " zone's end and are left as the network turns them", Math.toDegrees(turns[most]),
                turns[most] / turns[least], Math.toDegrees(turns[least])));
        // a run that calibrates on that split says the same: train on the file (the same train split and seed, so
        // the same network) with "deadZone": {"validPatterns": 0}
        Path onSplit = CliRun.write(dir, "on-split.json", String.format(CONFIG, 15,
                ", \"deadZone\": {\"validPatterns\": 0}"));
        CliRun t = CliRun.of("train", onSplit, "--data", tailCsv, "--out", dir.resolve("t-split"));
        assertThat(t.exitCode()).as(t.err()).isZero();
        assertThat(NetFile.read(dir.resolve("t-split").resolve(TrainingRun.NET)).network().parameters())
                .containsExactly(NetFile.read(zoned).network().parameters());
        assertThat(t.out()).contains("dead zone " + zone.startDeg() + " to " + zone.endDeg()
                + " deg (training.deadZone)").contains("the cap bound: the 99.5-th percentile is "
                + String.format(java.util.Locale.ROOT, "%.3f", Math.toDegrees(turns[most]))).contains("5.00 %");
        // where it does not bind, nothing is said of it
        assertThat(CliRun.of("train", config, "--out", dir.resolve("t-plain")).out()).contains("dead zone ")
                .doesNotContain("the cap bound");
        CliRun plainRun = CliRun.of("calibrate", zoned, "--out", dir.resolve("uncapped.json"));
        assertThat(plainRun.out()).contains("wrote").doesNotContain("the cap bound");
    }

    @Test
    void contradictoryOrUnusableRequestsAreRefusedInOneLine() {
        Path out = dir.resolve("never.json");
        Path noConfig = dir.resolve("no-config.json");
        NetFile n = NetFile.read(plain);
        new NetFile(n.network(), n.target(), n.limbAxis(), n.constraint(), null).write(noConfig);
        Path tiny = CliRun.write(dir, "tiny.json", String.format(CONFIG, 0.2, ""));
        assertThat(CliRun.of("train", tiny, "--out", dir.resolve("tiny")).exitCode()).isZero();
        Object[][] bad = {
            {ExitCodes.USAGE, "evojoint: --valid-patterns must be an integer in [0, 1000000], got -1",
                new Object[] {"calibrate", zoned, "--out", out, "--valid-patterns", "-1"}},
            {ExitCodes.USAGE, "--valid-patterns must be an integer in [0, 1000000], got 1000001",
                new Object[] {"calibrate", zoned, "--out", out, "--valid-patterns", "1000001"}},
            {ExitCodes.USAGE, "--valid-patterns 5 draws its own valid patterns and --data calibrates on the file's"
                + " validation split: give one of them",
                new Object[] {"calibrate", zoned, "--out", out, "--valid-patterns", "5", "--data", csv}},
            {ExitCodes.USAGE, "--valid-patterns 0 calibrates on a dataset's validation split: give it with --data"
                + " FILE.csv", new Object[] {"calibrate", zoned, "--out", out, "--valid-patterns", "0"}},
            {ExitCodes.BAD_INPUT, noConfig + ": its provenance holds no configuration to draw valid patterns from;"
                + " calibrate on a dataset's validation split with --data FILE.csv",
                new Object[] {"calibrate", noConfig, "--out", out}},
            {ExitCodes.BAD_INPUT, dir.resolve("tiny").resolve(TrainingRun.NET) + ": --valid-patterns: cannot draw"
                + " 2000 valid patterns to calibrate the dead zone on: only 0.00",
                new Object[] {"calibrate", dir.resolve("tiny").resolve(TrainingRun.NET), "--out", out}},
        };
        for (Object[] b : bad) {
            CliRun r = CliRun.of((Object[]) b[2]);
            assertThat(r.exitCode()).as(r.err()).isEqualTo(b[0]);
            assertThat(r.errLines()).hasSize(1);
            assertThat(r.err()).contains((String) b[1]);
        }
        assertThat(CliRun.of("calibrate", dir.resolve("tiny").resolve(TrainingRun.NET), "--out", out).err())
                .contains("of the sampler's draws are valid; draw fewer, or calibrate on a dataset's validation"
                        + " split with --data FILE.csv");
        assertThat(Files.exists(out)).isFalse();
        assertThat(CliRun.of("calibrate", "--help").out()).contains("--valid-patterns=N", "(default: 2000)");
    }
}
