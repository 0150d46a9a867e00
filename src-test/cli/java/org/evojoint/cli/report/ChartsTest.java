package org.evojoint.cli.report;

import static org.assertj.core.api.Assertions.assertThat;

import org.jfree.chart.axis.TickUnit;
import org.jfree.chart.axis.TickUnits;
import org.junit.jupiter.api.Test;

/** The linear axes' tick steps: neighbouring ticks of every step read differently, without needless digits. */
class ChartsTest {

    @Test
    void neighbouringTicksOfEveryStepReadDifferently() {
        TickUnits units = Charts.decimalTickUnits();
        for (int e = -10; e <= 10; e++) {
            for (double m : new double[] {1, 2, 2.5, 5}) {
                double step = m * Math.pow(10, e);
                TickUnit u = units.getCeilingTickUnit(step);
                assertThat(u.getSize()).isEqualTo(step);
                for (int k = -3; k < 40; k++) { // around zero and away from it
                    String a = u.valueToString(k * step), b = u.valueToString((k + 1) * step);
                    assertThat(a).as("step %s, tick %d", step, k).isNotEqualTo(b);
                }
            }
        }
    }

    @Test
    void aStepOfFiveTenThousandthsHasFourDecimals() {
        TickUnit u = Charts.decimalTickUnits().getCeilingTickUnit(0.0005);
        // JFreeChart's standard units read both as "0.034"
        assertThat(u.valueToString(0.0335)).isEqualTo("0.0335");
        assertThat(u.valueToString(0.034)).isEqualTo("0.0340");
        assertThat(Charts.decimalTickUnits().getCeilingTickUnit(2.5).valueToString(7.5)).isEqualTo("7.5");
        assertThat(Charts.decimalTickUnits().getCeilingTickUnit(50).valueToString(150)).isEqualTo("150");
    }
}
