package org.evojoint.gui.run.view;


import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The run view's number formats. */
class NumberTextTest {

    @Test
    void fourSignificantDigitsWithTrailingZerosKept() {
        assertThat(NumberText.significant(0.93218)).isEqualTo("0.9322");
        assertThat(NumberText.significant(0.822)).isEqualTo("0.8220");
        assertThat(NumberText.significant(12.3456)).isEqualTo("12.35");
        assertThat(NumberText.significant(0.0620649)).isEqualTo("0.06206");
        assertThat(NumberText.significant(0)).isEqualTo("0");
        assertThat(NumberText.significant(3.1e-5)).isEqualTo("3.100e-05");
        assertThat(NumberText.significant(2.5e7)).isEqualTo("2.500e+07");
    }

    @Test
    void errorsAreScientific() {
        assertThat(NumberText.scientific(3.10349e-5)).isEqualTo("3.103e-05");
        assertThat(NumberText.scientific(1.2)).isEqualTo("1.200e+00");
    }

    @Test
    void decadesAreTenToAPower() {
        assertThat(NumberText.decade(0)).isEqualTo("1");
        assertThat(NumberText.decade(1)).isEqualTo("10\u00B9");
        assertThat(NumberText.decade(-4)).isEqualTo("10\u207B\u2074");
        assertThat(NumberText.decade(12)).isEqualTo("10\u00B9\u00B2");
        for (int k : new int[] {0, 1, -4, 12, -10}) {
            assertThat(NumberText.decadeExponent(NumberText.decade(k))).isEqualTo(k);
        }
        assertThat(NumberText.decadeExponent("")).isNull();
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> NumberText.decadeExponent("2.5"))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("not a decade label: \"2.5\"");
    }
}
