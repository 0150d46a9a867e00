package org.evojoint.dataset;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.nio.file.Files;
import java.nio.file.Path;

import org.evojoint.io.InputFileException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** Orientation files: columns found by name, other columns kept, every malformed input named with its line. */
class OrientationCsvTest {

    @TempDir
    Path dir;

    private Path file(String text) throws Exception {
        Path p = dir.resolve("q.csv");
        Files.writeString(p, text);
        return p;
    }

    @Test
    void columnsAreFoundByNameAndRowsKeptAsWritten() throws Exception {
        Path p = file("\uFEFFjoint, z ,frame,x,w,y\r\nelbow,0,7,0.6,0.8,0\r\n\r\nknee,0.6,8,0,0,0.8\r\n");

        OrientationCsv f = OrientationCsv.read(p, false);

        assertThat(f.header()).isEqualTo("joint, z ,frame,x,w,y");
        assertThat(f.rows()).containsExactly("elbow,0,7,0.6,0.8,0", "knee,0.6,8,0,0,0.8");
        assertThat(f.lines()).containsExactly(2, 4);
        assertThat(f.q()[0]).containsExactly(0.8, 0.6, 0, 0);
        assertThat(f.q()[1]).containsExactly(0, 0, 0.8, 0.6);
        assertThat(f.scaled()).isZero();
    }

    /** Blank lines are skipped, before the header too (a leading blank line made the file "empty"). */
    @Test
    void blankLinesBeforeTheHeaderAreSkipped() throws Exception {
        Path p = file("\n  \r\nw,x,y,z\n1,0,0,0\n");

        OrientationCsv f = OrientationCsv.read(p, false);

        assertThat(f.header()).isEqualTo("w,x,y,z");
        assertThat(f.lines()).containsExactly(4);
        assertThat(catchThrowableOfType(() -> OrientationCsv.read(file("\n\nw,x\n1,0\n"), false),
                InputFileException.class)).hasMessageContaining("line 3: the header");
    }

    /** The norm is computed with scaling: tiny and huge quaternions are neither "zero" nor of infinite norm. */
    @Test
    void extremeNormsAreStatedTruly() throws Exception {
        assertThat(catchThrowableOfType(() -> OrientationCsv.read(file("w,x,y,z\n1e200,1e200,0,0\n"), false),
                InputFileException.class)).hasMessageContaining("line 2: the quaternion is not of unit length (norm"
                + " 1.414213562373095E200)");
        assertThat(catchThrowableOfType(() -> OrientationCsv.read(file("w,x,y,z\n1e-300,0,0,0\n"), false),
                InputFileException.class)).hasMessageContaining("(norm 1.0E-300)");
        assertThat(OrientationCsv.read(file("w,x,y,z\n1e-300,0,0,0\n0,1e200,1e200,0\n"), true).scaled()).isEqualTo(2);
    }

    @Test
    void aDatasetFileReadsByItsInputColumns() throws Exception {
        Path p = file("split,in_w,in_x,in_y,in_z,out_w,out_x,out_y,out_z,valid\ntest,0,1,0,0,1,0,0,0,0\n");

        assertThat(OrientationCsv.read(p, false).q()[0]).containsExactly(0, 1, 0, 0);
    }

    @Test
    void normalizeAllowsAndCountsWhatIsOffUnitLength() throws Exception {
        Path p = file("w,x,y,z\n2,0,0,0\n1,0,0,1e-12\n");

        OrientationCsv f = OrientationCsv.read(p, true);

        assertThat(f.q()[0]).as("as written").containsExactly(2, 0, 0, 0);
        assertThat(f.scaled()).as("within the unit tolerance is not counted").isEqualTo(1);
    }

    @ParameterizedTest(name = "{1}")
    @CsvSource(delimiter = '|', value = {
        "''|the file is empty",
        "frame,a,b,c,d\\n1,1,0,0,0|line 1: the header \"frame,a,b,c,d\" has no columns w, x, y, z",
        "w,x,y,z,w\\n1,0,0,0,1|line 1: the column w appears twice",
        "w,x,y,z\\n|the file has no orientations, only a header",
        "w,x,y,z\\n1,0,0,0\\n1,0,0|line 3: expected 4 fields as in the header, got 3",
        "w,x,y,z\\n1,0,zero,0|line 2: y is not a finite number: \"zero\"",
        "w,x,y,z\\n1,0,Infinity,0|line 2: y is not a finite number: \"Infinity\"",
        "w,x,y,z\\n0,0,0,0|line 2: the quaternion is zero",
        "w,x,y,z\\n1,0,0,0\\n2,0,0,0|line 3: the quaternion is not of unit length (norm 2.0); pass --normalize",
    })
    void malformedFilesAreOneLineErrorsNamingTheLine(String text, String message) throws Exception {
        Path p = file(text.replace("\\n", "\n"));

        InputFileException e = catchThrowableOfType(() -> OrientationCsv.read(p, false), InputFileException.class);

        assertThat(e).isNotNull();
        assertThat(e.getMessage()).startsWith(p + ": ").contains(message).doesNotContain("\n");
    }

    @Test
    void aMissingFileIsNamed() {
        Path p = dir.resolve("absent.csv");

        assertThat(catchThrowableOfType(() -> OrientationCsv.read(p, false), InputFileException.class))
                .hasMessage(p + ": no such file");
    }
}
