package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.evojoint.io.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** An unusable dataset file is one {@link InputFileException} naming the file and the line. */
class DatasetCsvErrorsTest {

    private static final String GOOD = "train,1,0,0,0,1,0,0,0,1";

    @TempDir
    Path dir;

    private InputFileException readFails(String content) throws Exception {
        Path f = dir.resolve("data.csv");
        Files.writeString(f, content, StandardCharsets.UTF_8);
        InputFileException e = catchThrowableOfType(InputFileException.class, () -> DatasetCsv.read(f));
        assertThat(e).as("no exception for %s", content).isNotNull();
        assertThat(e.path()).isEqualTo(f);
        assertThat(e.getMessage()).startsWith(f + ": ").doesNotContain("\n");
        return e;
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "too few fields      | train,1,0,0,0,1,0,0,0                  | expected 10 fields, got 9",
        "too many fields     | train,1,0,0,0,1,0,0,0,1,0              | expected 10 fields, got 11",
        "not a number        | train,1,zero,0,0,1,0,0,0,1             | in_x is not a finite number: \"zero\"",
        "empty number        | train,1,0,0,0,,0,0,0,1                 | out_w is not a finite number",
        "NaN                 | train,NaN,0,0,0,1,0,0,0,1              | in_w is not a finite number: \"NaN\"",
        "infinite target     | train,1,0,0,0,1,0,0,Infinity,1         | out_z is not a finite number",
        "unknown split       | training,1,0,0,0,1,0,0,0,1 | \"training\" (expected one of train, validation, test)",
        "valid 2             | train,1,0,0,0,1,0,0,0,2                | valid must be 0 or 1, got \"2\"",
        "valid true          | train,1,0,0,0,1,0,0,0,true             | valid must be 0 or 1, got \"true\"",
        "non-unit input      | train,1,1,0,0,1,0,0,0,1                | not a unit quaternion (norm 1.414",
        "zero input          | test,0,0,0,0,1,0,0,0,0                 | not a unit quaternion (norm 0.0)"})
    void badDataLineIsReportedWithItsNumber(String what, String line, String fragment) throws Exception {
        InputFileException e = readFails(DatasetCsv.HEADER + "\n" + GOOD + "\n" + line + "\n" + GOOD + "\n");

        assertThat(e.getMessage()).contains("line 3: ").contains(fragment);
    }

    @Test
    void lineNumbersCountBlankLines() throws Exception {
        InputFileException e = readFails(DatasetCsv.HEADER + "\n\n" + GOOD + "\n\ntrain,x,0,0,0,1,0,0,0,1\n");

        assertThat(e.getMessage()).contains("line 5: ");
    }

    @Test
    void inputWithinTheUnitToleranceIsAccepted() throws Exception {
        Path f = dir.resolve("ok.csv");
        Files.writeString(f, DatasetCsv.HEADER + "\ntrain,1.0000005,0,0,0,1,0,0,0,1\n");

        assertThat(DatasetCsv.read(f).train().input(0).w()).isEqualTo(1.0000005);
    }

    @Test
    void wrongHeader() throws Exception {
        InputFileException e = readFails("split,w,x,y,z,ow,ox,oy,oz,valid\n" + GOOD + "\n");

        assertThat(e.getMessage()).contains("line 1: unexpected header \"split,w,x,y,z")
                .contains("expected " + DatasetCsv.HEADER);
    }

    @Test
    void headerMissingFromDataFile() throws Exception {
        InputFileException e = readFails(GOOD + "\n");

        assertThat(e.getMessage()).contains("line 1: unexpected header");
    }

    @Test
    void leadingBlankLinesAreSkippedLikeEveryOtherBlankLine() throws Exception {
        Path f = dir.resolve("blank-first.csv");
        Files.writeString(f, "\n  \n" + DatasetCsv.HEADER + "\n" + GOOD + "\n", StandardCharsets.UTF_8);

        assertThat(DatasetCsv.read(f).train().size()).isEqualTo(1);
    }

    @Test
    void headerAfterBlankLinesIsCheckedAtItsOwnLine() throws Exception {
        InputFileException e = readFails("\n\nsplit,w,x\n" + GOOD + "\n");

        assertThat(e.getMessage()).contains("line 3: unexpected header \"split,w,x\"");
    }

    @Test
    void onlyBlankLinesIsEmpty() throws Exception {
        InputFileException e = readFails("\n \n\n");

        assertThat(e.getMessage()).contains("empty").contains(DatasetCsv.HEADER);
    }

    @Test
    void emptyFile() throws Exception {
        InputFileException e = readFails("");

        assertThat(e.getMessage()).contains("empty").contains(DatasetCsv.HEADER);
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("absent.csv");

        InputFileException e = catchThrowableOfType(InputFileException.class, () -> DatasetCsv.read(f));

        assertThat(e.getMessage()).isEqualTo(f + ": no such file");
    }

    @Test
    void directoryInsteadOfFile() {
        InputFileException e = catchThrowableOfType(InputFileException.class, () -> DatasetCsv.read(dir));

        assertThat(e.getMessage()).isEqualTo(dir + ": is a directory, not a file");
    }

    @Test
    void binaryFile() throws Exception {
        Path f = dir.resolve("data.csv");
        Files.write(f, new byte[] {(byte) 0xC3, (byte) 0x28, '\n'});

        InputFileException e = catchThrowableOfType(InputFileException.class, () -> DatasetCsv.read(f));

        assertThat(e.getMessage()).isEqualTo(f + ": not a UTF-8 text file");
    }
}
