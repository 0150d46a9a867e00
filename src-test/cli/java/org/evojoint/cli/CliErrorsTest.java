package org.evojoint.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Every failure: a non-zero exit code, one line on stderr starting with "evojoint", no stack trace. */
class CliErrorsTest {

    @TempDir
    static Path dir;

    private static Path file(String name, String content) {
        return CliRun.write(dir, name, content);
    }

    static Stream<Arguments> failures() {
        Path out = dir.resolve("never.csv");
        Path missing = dir.resolve("missing.json");
        Path malformed = file("malformed.json", "{\n  \"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20,}\n}\n");
        Path degenerate = file("degenerate.json", "{\"constraint\": {\"type\": \"polygon\", \"center\": \"Y\","
                + " \"vertices\": [[1, 1, 1], [-1, 1, -1], [1, 1, -1], [-1, 1, 1]]}}");
        Path unknownKey = file("unknown.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"trian\": 5}}");
        Path impossible = file("impossible.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 0.01},"
                + " \"dataset\": {\"train\": 1, \"validation\": 0, \"test\": 0, \"invalidShare\": 0}}");
        Path badCsv = file("bad.csv", "split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid\n"
                + "train,1,0,0,0,1,0,0,0,2\n");
        Path headerOnly = file("header.csv", "split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid\n");
        Path nan = file("nan.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": NaN}}");
        Path noValidation = file("novalidation.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"train\": 10, \"validation\": 0, \"test\": 0},"
                + " \"evolution\": {\"generations\": 1, \"population\": 2}}");
        Path smallSeed = file("smallseed.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"seed\": -99999999999999999999}}");
        Path bandOnly = file("bandonly.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"boundaryBandDeg\": 5}}");
        Path bothShares = file("bothshares.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"boundaryShare\": 0.5, \"invalidShare\": 0.5}}");
        Path thinBand = file("thinband.json", "{\"constraint\": {\"type\": \"cone\", \"radiusDeg\": 20},"
                + " \"dataset\": {\"boundaryShare\": 1, \"boundaryBandDeg\": 1e-5}}");
        Path good = CliRun.sample(CliRun.REGULAR);
        return Stream.of(
                Arguments.of("a boundary band without a share", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", bandOnly, "--out", out},
                        bandOnly + ": dataset.boundaryBandDeg: needs dataset.boundaryShare"),
                Arguments.of("both shares", ExitCodes.BAD_INPUT, new Object[] {"dataset", bothShares, "--out", out},
                        bothShares + ": dataset.boundaryShare: cannot be combined with dataset.invalidShare"),
                Arguments.of("a boundary band no draw reaches", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", thinBand, "--out", out},
                        "cannot give the train split a dataset.boundaryShare of 1 within dataset.boundaryBandDeg"),
                Arguments.of("NaN in a configuration", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", nan, "--out", out}, "JSON has no NaN or Infinity; constraint.radiusDeg"),
                Arguments.of("evolution without validation patterns", ExitCodes.BAD_INPUT,
                        new Object[] {"evolve", noValidation, "--out", dir.resolve("never-run")},
                        noValidation + ": dataset.validation: evolution needs validation patterns"),
                Arguments.of("seed below the range", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", smallSeed, "--out", out}, "dataset.seed: is too small"),
                Arguments.of("missing config", ExitCodes.BAD_INPUT, new Object[] {"dataset", missing, "--out", out},
                        missing + ": no such file"),
                Arguments.of("malformed config", ExitCodes.BAD_INPUT, new Object[] {"dataset", malformed, "--out", out},
                        malformed + ": malformed JSON at line 2, column "),
                Arguments.of("degenerate polygon", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", degenerate, "--out", out}, degenerate + ": constraint.vertices: "),
                Arguments.of("unknown config key", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", unknownKey, "--out", out}, unknownKey + ": dataset.trian: unknown key"),
                Arguments.of("impossible balancing", ExitCodes.BAD_INPUT,
                        new Object[] {"dataset", impossible, "--out", out}, "cannot balance the train split"),
                Arguments.of("output is a directory", ExitCodes.IO_ERROR, new Object[] {"dataset", good, "--out", dir},
                        "is a directory"),
                Arguments.of("malformed csv", ExitCodes.BAD_INPUT, new Object[] {"pca", badCsv},
                        badCsv + ": line 2: valid must be 0 or 1"),
                Arguments.of("missing csv", ExitCodes.BAD_INPUT, new Object[] {"pca", dir.resolve("none.csv")},
                        "none.csv: no such file"),
                Arguments.of("csv without patterns", ExitCodes.BAD_INPUT, new Object[] {"pca", headerOnly},
                        "PCA needs at least 2"),
                Arguments.of("unknown option", ExitCodes.USAGE, new Object[] {"dataset", good, "--out", out, "--frobnicate"},
                        "--frobnicate"),
                Arguments.of("missing --out", ExitCodes.USAGE, new Object[] {"dataset", good}, "--out"),
                Arguments.of("missing config argument", ExitCodes.USAGE, new Object[] {"dataset", "--out", out},
                        "CONFIG.json"),
                Arguments.of("bad seed", ExitCodes.USAGE, new Object[] {"dataset", good, "--out", out, "--seed", "x"},
                        "--seed"),
                Arguments.of("unknown pca split", ExitCodes.USAGE, new Object[] {"pca", headerOnly, "--split", "tset"},
                        "--split must be train, validation, test or all, got 'tset'"),
                Arguments.of("unknown bench part", ExitCodes.USAGE, new Object[] {"bench", "--only", "querry"},
                        "--only takes training, batch, query, evolution, got 'querry'"),
                Arguments.of("no command", ExitCodes.USAGE, new Object[] {}, "command"),
                Arguments.of("unknown command", ExitCodes.USAGE, new Object[] {"frobnicate"}, "frobnicate"),
                Arguments.of("unknown root option", ExitCodes.USAGE, new Object[] {"--colour"}, "--colour"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("failures")
    void failsWithOneCleanLine(String what, int expectedCode, Object[] args, String fragment) {
        assumeTrue(System.getenv("EVOJOINT_DEBUG") == null, "EVOJOINT_DEBUG asks for stack traces");
        CliRun r = CliRun.of(args);

        assertThat(r.exitCode()).as(r.err()).isEqualTo(expectedCode);
        assertThat(r.errLines()).as(r.err()).hasSize(1);
        assertThat(r.err()).startsWith("evojoint").contains(fragment).endsWith(System.lineSeparator())
                .doesNotContain("\tat ").doesNotContain("Exception");
        assertThat(r.out()).isEmpty();
        assertThat(dir.resolve("never.csv")).doesNotExist();
    }
}
