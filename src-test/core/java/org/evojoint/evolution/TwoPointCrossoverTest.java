package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;

import org.evojoint.genome.BitGenome;
import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;

/** Cut points are uniform over all pairs {@code 0 <= a < b <= L}; children swap exactly {@code [a, b)}. */
class TwoPointCrossoverTest {

    @Test
    void cutPointsAreOrderedDistinctAndInRange() {
        Rng rng = Rng.seeded(1);
        for (int length : new int[] {1, 2, 3, 17, 64, 65, 401}) {
            boolean sawZero = false, sawLength = false;
            for (int i = 0; i < 5000; i++) {
                int[] c = TwoPointCrossover.cutPoints(length, rng);
                assertThat(c).hasSize(2);
                assertThat(c[0]).isGreaterThanOrEqualTo(0).isLessThan(c[1]);
                assertThat(c[1]).isLessThanOrEqualTo(length);
                sawZero |= c[0] == 0;
                sawLength |= c[1] == length;
            }
            assertThat(sawZero && sawLength).as("both ends reachable for L = %d", length).isTrue();
        }
        assertThat(TwoPointCrossover.cutPoints(1, rng)).containsExactly(0, 1);
    }

    @Test
    void everyUnorderedPairIsEquallyLikely() {
        int length = 10, pairs = (length + 1) * length / 2; // 55
        long[] count = new long[pairs];
        Rng rng = Rng.seeded(2);
        int draws = 1000 * pairs;
        for (int i = 0; i < draws; i++) {
            int[] c = TwoPointCrossover.cutPoints(length, rng);
            count[pairIndex(c[0], c[1], length)]++;
        }
        double[] p = new double[pairs];
        java.util.Arrays.fill(p, 1.0 / pairs);

        assertThat(Statistics.chiSquare(count, p)).isLessThan(Statistics.critical(pairs - 1));
    }

    private static int pairIndex(int a, int b, int length) {
        int k = 0;
        for (int i = 0; i <= length; i++) {
            for (int j = i + 1; j <= length; j++) {
                if (i == a && j == b) {
                    return k;
                }
                k++;
            }
        }
        throw new AssertionError(a + ", " + b);
    }

    @Test
    void childrenSwapExactlyTheSegmentAndConserveEveryPosition() {
        Rng rng = Rng.seeded(3);
        for (int trial = 0; trial < 200; trial++) {
            int length = 1 + rng.nextInt(150);
            BitGenome x = random(length, rng), y = random(length, rng);
            int[] cut = TwoPointCrossover.cutPoints(length, rng);

            BitGenome[] kids = TwoPointCrossover.cross(x, y, cut);

            assertThat(kids[0].length()).isEqualTo(length);
            assertThat(kids[1].length()).isEqualTo(length);
            for (int i = 0; i < length; i++) {
                boolean inside = i >= cut[0] && i < cut[1];
                assertThat(kids[0].get(i)).isEqualTo(inside ? y.get(i) : x.get(i));
                assertThat(kids[1].get(i)).isEqualTo(inside ? x.get(i) : y.get(i));
                assertThat((kids[0].get(i) ? 1 : 0) + (kids[1].get(i) ? 1 : 0))
                        .isEqualTo((x.get(i) ? 1 : 0) + (y.get(i) ? 1 : 0));
            }
        }
    }

    @Test
    void aFullCutSwapsTheParents() {
        BitGenome x = BitGenome.parse("1100101"), y = BitGenome.parse("0011010");

        BitGenome[] kids = TwoPointCrossover.cross(x, y, new int[] {0, 7});
        BitGenome[] mid = TwoPointCrossover.cross(x, y, new int[] {2, 5});

        assertThat(kids).containsExactly(y, x);
        assertThat(mid[0].toString()).isEqualTo("1111001");
        assertThat(mid[1].toString()).isEqualTo("0000110");
        assertThat(x.toString()).as("parents unchanged").isEqualTo("1100101");
    }

    static BitGenome random(int length, Rng rng) {
        BitGenome.Builder b = BitGenome.builder(length);
        for (int i = 0; i < length; i++) {
            b.set(i, rng.nextBoolean());
        }
        return b.build();
    }
}
