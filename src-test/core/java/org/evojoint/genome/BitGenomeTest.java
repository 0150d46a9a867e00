package org.evojoint.genome;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.CharRange;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.StringLength;

/** The bit string: text round trip, most-significant-first integers, counts. */
class BitGenomeTest {

    @Property(tries = 300, seed = "20260604")
    void parseAndToStringRoundTrip(@ForAll @CharRange(from = '0', to = '1') @StringLength(max = 300) String bits) {
        BitGenome g = BitGenome.parse(bits);

        assertThat(g.toString()).isEqualTo(bits);
        assertThat(g.length()).isEqualTo(bits.length());
        assertThat(g.cardinality()).isEqualTo((int) bits.chars().filter(c -> c == '1').count());
        for (int i = 0; i < bits.length(); i++) {
            assertThat(g.get(i)).isEqualTo(bits.charAt(i) == '1');
        }
        assertThat(BitGenome.parse(bits)).isEqualTo(g).hasSameHashCodeAs(g);
        assertThat(g.toBuilder().build()).isEqualTo(g);
    }

    @Property(tries = 300, seed = "20260605")
    void setBitsAndBitsRoundTripMostSignificantFirst(@ForAll @IntRange(min = 0, max = 100) int from,
                                                     @ForAll @IntRange(min = 1, max = 20) int count,
                                                     @ForAll @IntRange(min = 0, max = (1 << 20) - 1) int value) {
        int v = value & ((1 << count) - 1);
        BitGenome g = BitGenome.builder(from + count + 7).setBits(from, count, v).build();

        assertThat(g.bits(from, count)).isEqualTo(v);
        String s = g.toString();
        String binary = Integer.toBinaryString(v);
        String expected = "0".repeat(count - binary.length()) + binary;
        assertThat(s.substring(from, from + count)).isEqualTo(expected);
        assertThat(s.substring(0, from) + s.substring(from + count)).doesNotContain("1");
    }

    @Example
    void bitsReadsTheFirstBitAsTheMostSignificant() {
        BitGenome g = BitGenome.parse("0101100");

        assertThat(g.bits(0, 4)).isEqualTo(0b0101);
        assertThat(g.bits(1, 4)).isEqualTo(0b1011);
        assertThat(g.bits(3, 2)).isEqualTo(0b11);
        assertThat(g.bits(6, 1)).isZero();
        assertThat(g.bits(2, 0)).isZero();
    }

    @Example
    void lengthMattersForEquality() {
        assertThat(BitGenome.parse("0")).isNotEqualTo(BitGenome.parse("00"));
        assertThat(BitGenome.zeros(70)).isEqualTo(BitGenome.parse("0".repeat(70)));
        assertThat(BitGenome.parse("1".repeat(130)).cardinality()).isEqualTo(130);
    }

    @Example
    void distanceCountsDifferingBitsAcrossWords() {
        BitGenome a = BitGenome.parse("1".repeat(64) + "0101");
        BitGenome b = BitGenome.parse("0" + "1".repeat(63) + "1100");

        assertThat(a.distance(b)).isEqualTo(3);
        assertThat(a.distance(a)).isZero();
    }

    @Example
    void flipAndSet() {
        BitGenome g = BitGenome.zeros(10).toBuilder().flip(3).flip(9).set(0, true).set(9, false).build();

        assertThat(g.toString()).isEqualTo("1001000000");
    }

    @Example
    void badInputIsRefused() {
        assertThatThrownBy(() -> BitGenome.parse("0120")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("'2' at 2");
        assertThatThrownBy(() -> BitGenome.zeros(5).get(5)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> BitGenome.zeros(5).get(-1)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> BitGenome.builder(5).set(5, true)).isInstanceOf(IndexOutOfBoundsException.class);
    }
}
