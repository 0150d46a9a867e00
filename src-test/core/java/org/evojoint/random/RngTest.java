package org.evojoint.random;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.HashSet;
import java.util.Set;
import java.util.function.LongSupplier;

import org.junit.jupiter.api.Test;

/**
 * Reproducibility and rough distribution checks. Every generator here is seeded with a constant, so the
 * statistical checks are deterministic; their thresholds are the 99.9 % quantiles, so a correct generator
 * passes them with any seed but a biased one (say 1 % off on one bucket at 10^6 draws) does not.
 */
class RngTest {

    private static final long SEED = 20240917L;

    private static long[] firstLongs(Rng rng, int n) {
        long[] out = new long[n];
        for (int i = 0; i < n; i++) {
            out[i] = rng.nextLong();
        }
        return out;
    }

    @Test
    void sameSeedGivesTheSameSequence() {
        assertThat(firstLongs(Rng.seeded(SEED), 1000)).isEqualTo(firstLongs(Rng.seeded(SEED), 1000));
        assertThat(firstLongs(Rng.seeded(SEED), 8)).isNotEqualTo(firstLongs(Rng.seeded(SEED + 1), 8));
    }

    @Test
    void outputsDoNotRepeatInALongRun() {
        Rng rng = Rng.seeded(0);
        Set<Long> seen = new HashSet<>();
        for (int i = 0; i < 100_000; i++) {
            seen.add(rng.nextLong());
        }
        assertThat(seen).hasSize(100_000);
    }

    @Test
    void streamsAreReproducibleAndDifferAcrossPaths() {
        assertThat(firstLongs(Rng.stream(SEED, 3, 7), 100)).isEqualTo(firstLongs(Rng.stream(SEED, 3, 7), 100));
        long[][] paths = {{}, {0}, {1}, {2}, {-1}, {0, 0}, {0, 1}, {1, 0}, {3, 7}, {7, 3}, {3, 7, 0}};
        Set<Long> firsts = new HashSet<>();
        for (long[] path : paths) {
            firsts.add(Rng.stream(SEED, path).nextLong());
        }
        firsts.add(Rng.stream(SEED + 1, 3, 7).nextLong());
        firsts.add(Rng.seeded(SEED).nextLong());
        assertThat(firsts).as("first outputs of distinct streams").hasSize(paths.length + 2);
    }

    @Test
    void neighbouringStreamsAreUncorrelated() {
        Rng a = Rng.stream(SEED, 0), b = Rng.stream(SEED, 1);
        int n = 100_000;
        double sab = 0, sa = 0, sb = 0, saa = 0, sbb = 0;
        for (int i = 0; i < n; i++) {
            double x = a.nextDouble(), y = b.nextDouble();
            sab += x * y;
            sa += x;
            sb += y;
            saa += x * x;
            sbb += y * y;
        }
        double cov = sab / n - sa / n * sb / n;
        double corr = cov / Math.sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
        assertThat(Math.abs(corr)).isLessThan(3.3 / Math.sqrt(n)); // ~99.9 % for independent streams
    }

    @Test
    void restoredStateContinuesIdentically() {
        Rng rng = Rng.seeded(SEED);
        for (int i = 0; i < 37; i++) {
            rng.nextGaussian();
        }
        long[] state = rng.state();
        Rng restored = Rng.fromState(state);
        Rng copy = rng.copy();
        state[0] ^= 1; // the returned state is a snapshot, not a view
        long[] expected = firstLongs(rng, 500);
        assertThat(firstLongs(restored, 500)).isEqualTo(expected);
        assertThat(firstLongs(copy, 500)).isEqualTo(expected);
        assertThatThrownBy(() -> Rng.fromState(new long[3])).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("4 words");
    }

    @Test
    void allZeroStateIsNotAFixedPoint() {
        Rng rng = Rng.fromState(new long[4]);
        long[] out = firstLongs(rng, 4);
        assertThat(out).isNotEqualTo(new long[4]);
    }

    @Test
    void nextDoubleIsInTheUnitIntervalWithMeanAndVarianceOfAUniform() {
        Rng rng = Rng.seeded(SEED);
        int n = 200_000;
        double sum = 0, sumSq = 0, min = 1, max = 0;
        for (int i = 0; i < n; i++) {
            double d = rng.nextDouble();
            assertThat(d).isGreaterThanOrEqualTo(0.0).isLessThan(1.0);
            sum += d;
            sumSq += d * d;
            min = Math.min(min, d);
            max = Math.max(max, d);
        }
        double mean = sum / n, var = sumSq / n - mean * mean;
        assertThat(Math.abs(mean - 0.5)).isLessThan(3.3 * Math.sqrt(1.0 / 12 / n));
        assertThat(var).isCloseTo(1.0 / 12, org.assertj.core.data.Offset.offset(0.002));
        assertThat(min).isLessThan(1e-4);
        assertThat(max).isGreaterThan(1 - 1e-4);
        Rng r = Rng.seeded(SEED);
        for (int i = 0; i < 1000; i++) {
            assertThat(r.nextDouble(-3, 5)).isGreaterThanOrEqualTo(-3.0).isLessThan(5.0);
        }
    }

    /** Pearson's chi-square statistic of the counts against equal expected counts. */
    private static double chiSquare(long[] counts) {
        long n = 0;
        for (long c : counts) {
            n += c;
        }
        double expected = (double) n / counts.length, chi = 0;
        for (long c : counts) {
            chi += (c - expected) * (c - expected) / expected;
        }
        return chi;
    }

    private static long[] histogram(int buckets, int n, LongSupplier bucketOfDraw) {
        long[] counts = new long[buckets];
        for (int i = 0; i < n; i++) {
            counts[(int) bucketOfDraw.getAsLong()]++;
        }
        return counts;
    }

    @Test
    void nextIntIsInRangeAndUniformForSmallBounds() {
        // 99.9 % quantiles of chi-square with 9 and 6 degrees of freedom
        Rng rng = Rng.seeded(SEED);
        assertThat(chiSquare(histogram(10, 200_000, () -> rng.nextInt(10)))).isLessThan(27.88);
        assertThat(chiSquare(histogram(7, 200_000, () -> rng.nextInt(7)))).isLessThan(22.46);
        for (int i = 0; i < 100; i++) {
            assertThat(rng.nextInt(1)).isZero();
        }
    }

    @Test
    void nextIntIsUniformForALargeBoundThatNeedsRejection() {
        // a bound near 2^31: Lemire's rejection loop runs for ~7 % of the draws (2^32 mod bound = 294,967,274)
        int bound = 2_000_000_011;
        Rng rng = Rng.seeded(SEED);
        long[] counts = histogram(10, 200_000, () -> {
            int v = rng.nextInt(bound);
            assertThat(v).isBetween(0, bound - 1);
            return (long) v * 10 / bound;
        });
        assertThat(chiSquare(counts)).isLessThan(27.88);
        assertThat(Rng.seeded(1).nextInt(Integer.MAX_VALUE)).isBetween(0, Integer.MAX_VALUE - 1);
    }

    @Test
    void nextIntRefusesNonPositiveBounds() {
        Rng rng = Rng.seeded(SEED);
        assertThatThrownBy(() -> rng.nextInt(0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> rng.nextInt(-5)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void nextGaussianHasMeanZeroVarianceOneAndNormalTails() {
        Rng rng = Rng.seeded(SEED);
        int n = 200_000, beyondTwo = 0;
        double sum = 0, sumSq = 0, sumFourth = 0;
        for (int i = 0; i < n; i++) {
            double g = rng.nextGaussian();
            sum += g;
            sumSq += g * g;
            sumFourth += g * g * g * g;
            if (Math.abs(g) > 2) {
                beyondTwo++;
            }
        }
        double mean = sum / n, var = sumSq / n - mean * mean;
        assertThat(Math.abs(mean)).isLessThan(3.3 / Math.sqrt(n));
        assertThat(Math.abs(var - 1)).isLessThan(3.3 * Math.sqrt(2.0 / n));
        assertThat(sumFourth / n).isBetween(2.9, 3.1); // kurtosis of a normal: 3
        assertThat((double) beyondTwo / n).isBetween(0.0435, 0.0475); // P(|Z| > 2) = 0.0455
    }

    @Test
    void nextBooleanIsFair() {
        Rng rng = Rng.seeded(SEED);
        int n = 100_000, heads = 0, biased = 0;
        for (int i = 0; i < n; i++) {
            heads += rng.nextBoolean() ? 1 : 0;
            biased += rng.nextBoolean(0.25) ? 1 : 0;
        }
        assertThat(Math.abs(heads - n / 2.0)).isLessThan(3.3 * Math.sqrt(n * 0.25));
        assertThat(Math.abs(biased - n / 4.0)).isLessThan(3.3 * Math.sqrt(n * 0.25 * 0.75));
    }
}
