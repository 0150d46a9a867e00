package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.evojoint.dataset.TargetKind;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** eval and correct failures: the exit code, one line on stderr starting with "evojoint", no stack trace. */
class CliNetErrorsTest {

    @TempDir
    static Path dir;

    private static Path file(String name, String content) {
        return CliRun.write(dir, name, content);
    }

    static Stream<Arguments> failures() throws Exception {
        TrainedNets.Fixture f = TrainedNets.write(dir, TargetKind.CORRECTION);
        Path net = f.net(), csv = f.csv(), out = dir.resolve("never.csv");
        Path correctedCsv = TrainedNets.write(dir, TargetKind.CORRECTED).csv();
        TrainedNets.Fixture endpoint = TrainedNets.write(dir, TargetKind.ENDPOINT);
        Path missing = dir.resolve("missing.json");
        Path notJson = file("not.json", "{\"format\": \"evojoint-net\",\n \"version\": 1,,}");
        Path badWeight = file("bad-weight.json", Files.readString(net).replaceFirst("\"weight\" : [^,\\n]+",
                "\"weight\" : \"heavy\""));
        Path config = CliRun.sample(CliRun.REGULAR);
        Path headerOnly = file("header.csv", "split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid\n");
        Path badCsv = file("bad.csv", "split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid\n"
                + "train,2,0,0,0,1,0,0,0,1\n");
        Path exists = file("exists.csv", "keep\n");
        return Stream.of(
                Arguments.of("eval: missing net", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", missing, "--data", csv, "--out", out}, missing + ": no such file"),
                Arguments.of("eval: net is not JSON", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", notJson, "--data", csv, "--out", out},
                        notJson + ": malformed JSON at line 2"),
                Arguments.of("eval: malformed net", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", badWeight, "--data", csv, "--out", out},
                        badWeight + ": links[0].weight: must be a number, got the string \"heavy\""),
                Arguments.of("eval: a configuration is not a net", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", config, "--data", csv}, "not an evojoint net file"),
                Arguments.of("eval: missing data", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", net, "--data", dir.resolve("none.csv"), "--out", out},
                        "none.csv: no such file"),
                Arguments.of("eval: malformed data", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", net, "--data", badCsv, "--out", out},
                        badCsv + ": line 2: the input is not a unit quaternion"),
                Arguments.of("eval: data without patterns", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", net, "--data", headerOnly, "--out", out}, "the file has no patterns"),
                Arguments.of("eval: existing output", ExitCodes.OUTPUT_EXISTS,
                        new Object[] {"eval", net, "--data", csv, "--out", exists},
                        exists + " already exists; pass --force to replace it"),
                Arguments.of("eval: output is a directory", ExitCodes.IO_ERROR,
                        new Object[] {"eval", net, "--data", csv, "--out", dir}, "is a directory"),
                Arguments.of("eval: missing --data", ExitCodes.USAGE, new Object[] {"eval", net}, "--data"),
                Arguments.of("eval: dataset of another target kind", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", net, "--data", correctedCsv, "--out", out},
                        "its targets are corrected quaternions, but the net outputs correction quaternions"),
                Arguments.of("eval: an endpoint dataset for a correction net", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", net, "--data", endpoint.csv(), "--out", out},
                        "its targets are endpoint quaternions, but the net outputs correction quaternions"),
                Arguments.of("eval: a corrected dataset for an endpoint net", ExitCodes.BAD_INPUT,
                        new Object[] {"eval", endpoint.net(), "--data", correctedCsv, "--out", out},
                        "its targets are corrected quaternions, but the net outputs endpoint quaternions"),
                Arguments.of("eval: negative threshold", ExitCodes.USAGE,
                        new Object[] {"eval", net, "--data", csv, "--threshold", "-1"}, "--threshold must be in [0, 180]"),
                Arguments.of("eval: threshold not a number", ExitCodes.USAGE,
                        new Object[] {"eval", net, "--data", csv, "--threshold", "wide"}, "'wide' is not a double"),
                Arguments.of("correct: missing net", ExitCodes.BAD_INPUT,
                        new Object[] {"correct", missing, 1, 0, 0, 0}, missing + ": no such file"),
                Arguments.of("correct: malformed net", ExitCodes.BAD_INPUT,
                        new Object[] {"correct", badWeight, 1, 0, 0, 0}, "links[0].weight: must be a number"),
                Arguments.of("correct: not a unit quaternion", ExitCodes.BAD_INPUT,
                        new Object[] {"correct", net, 0.9, -0.1, 0.4, 0},
                        "the quaternion (0.9, -0.1, 0.4, 0.0) is not of unit length (norm 0.98994949"),
                Arguments.of("correct: not a unit quaternion mentions --normalize", ExitCodes.BAD_INPUT,
                        new Object[] {"correct", net, 1, 1, 0, 0}, "pass --normalize to normalise it"),
                Arguments.of("correct: zero quaternion even with --normalize", ExitCodes.BAD_INPUT,
                        new Object[] {"correct", net, 0, 0, 0, 0, "--normalize"}, "is zero, which is no rotation"),
                Arguments.of("correct: not a number", ExitCodes.USAGE,
                        new Object[] {"correct", net, "1", "zero", "0", "0"}, "(X): 'zero' is not a double"),
                Arguments.of("correct: a word that looks like an option", ExitCodes.USAGE,
                        new Object[] {"correct", net, "-x", "0", "0", "0"}, "Unknown option: '-x'"),
                Arguments.of("correct: a decimal comma", ExitCodes.USAGE,
                        new Object[] {"correct", net, "-0,5", "0", "0", "0"}, "Unknown option: '-0,5'"),
                Arguments.of("correct: NaN", ExitCodes.USAGE,
                        new Object[] {"correct", net, "1", "0", "0", "NaN"}, "W, X, Y and Z must be finite numbers"),
                Arguments.of("correct: infinity", ExitCodes.USAGE,
                        new Object[] {"correct", net, "-Infinity", "0", "0", "0"}, "must be finite numbers"),
                Arguments.of("correct: missing component", ExitCodes.USAGE,
                        new Object[] {"correct", net, "1", "0", "0"}, "Z"),
                Arguments.of("correct: too many numbers", ExitCodes.USAGE,
                        new Object[] {"correct", net, "1", "0", "0", "0", "0"}, "'0'"),
                Arguments.of("correct: unknown option", ExitCodes.USAGE,
                        new Object[] {"correct", net, "1", "0", "0", "0", "--jsno"}, "Unknown option: '--jsno'"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("failures")
    void failsWithOneCleanLine(String what, int expectedCode, Object[] args, String fragment) throws Exception {
        assumeTrue(System.getenv("EVOJOINT_DEBUG") == null, "EVOJOINT_DEBUG asks for stack traces");
        CliRun r = CliRun.of(args);

        assertThat(r.exitCode()).as(r.err()).isEqualTo(expectedCode);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.err()).startsWith("evojoint").contains(fragment).endsWith(System.lineSeparator())
                .doesNotContain("\tat ").doesNotContain("Exception");
        assertThat(r.out()).isEmpty();
        assertThat(dir.resolve("never.csv")).doesNotExist();
        assertThat(Files.readString(dir.resolve("exists.csv"))).isEqualTo("keep\n");
    }
}
