package org.evojoint.evolution;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;

import org.evojoint.random.Rng;
import org.junit.jupiter.api.Test;

/** Empirical selection frequencies against the analytic distributions of tournament selection. */
class TournamentSelectorTest {

    private static final int DRAWS = 200_000;

    @Test
    void deterministicBinaryTournamentPicksTheBetterOfTwo() {
        // fitness in shuffled order; rank r = number of individuals worse than i
        double[] fitness = {0.3, 0.9, 0.1, 0.5, 0.7, 0.2, 0.8, 0.4};
        int n = fitness.length;
        double[] p = new double[n];
        for (int i = 0; i < n; i++) {
            int r = rank(fitness, i);
            p[i] = (2.0 * r + 1) / (n * (double) n); // P(max of two uniform draws has rank r)
        }

        long[] count = frequencies(new TournamentSelector(2, 1.0), Populations.withFitness(fitness), 11);

        assertThat(Statistics.chiSquare(count, p)).isLessThan(Statistics.critical(n - 1));
        assertThat(count[2]).as("the worst wins only against itself")
                .isBetween((long) (DRAWS / 64.0 * 0.85), (long) (DRAWS / 64.0 * 1.15));
    }

    @Test
    void binaryTournamentWithWinProbabilityLetsTheWeakerWinSometimes() {
        double[] fitness = {0.3, 0.9, 0.1, 0.5, 0.7, 0.2};
        int n = fitness.length;
        double w = 0.75;
        double[] p = new double[n];
        for (int i = 0; i < n; i++) {
            int r = rank(fitness, i);
            // i is the better entrant in 2r + 1 of the n^2 draws (itself twice included), the worse in 2(n-1-r) + 1
            p[i] = (w * (2 * r + 1) + (1 - w) * (2 * (n - 1 - r) + 1)) / (n * (double) n);
        }

        long[] count = frequencies(new TournamentSelector(2, w), Populations.withFitness(fitness), 12);

        assertThat(Statistics.chiSquare(count, p)).isLessThan(Statistics.critical(n - 1));
    }

    @Test
    void largerTournamentsMatchTheEnumeratedDistributionWithTies() {
        // ties are ranked by index; enumerate all n^3 equally likely entrant triples
        double[] fitness = {0.4, 0.9, 0.4, 0.1, 0.9};
        double w = 0.6;
        double[] p = enumerate(fitness, 3, w);

        long[] count = frequencies(new TournamentSelector(3, w), Populations.withFitness(fitness), 13);

        assertThat(Statistics.chiSquare(count, p)).isLessThan(Statistics.critical(fitness.length - 1));
        // the analytic distribution favours the fit and, among equals, the lower index
        assertThat(p[1]).isGreaterThan(p[4]);
        assertThat(p[0]).isGreaterThan(p[2]);
    }

    @Test
    void deterministicTournamentsPreferTheLowerIndexAmongEquals() {
        double[] fitness = {0.5, 0.5, 0.5};
        double[] p = enumerate(fitness, 2, 1.0); // index 0 wins whenever drawn: 5/9, 1: 3/9, 2: 1/9
        assertThat(p).containsExactly(5 / 9.0, 3 / 9.0, 1 / 9.0);

        long[] count = frequencies(new TournamentSelector(2, 1.0), Populations.withFitness(fitness), 14);

        assertThat(Statistics.chiSquare(count, p)).isLessThan(Statistics.critical(2));
    }

    @Test
    void sizeOneIsUniform() {
        double[] fitness = {0.1, 0.2, 0.3, 0.4};
        long[] count = frequencies(new TournamentSelector(1, 0.5), Populations.withFitness(fitness), 15);

        assertThat(Statistics.chiSquare(count, new double[] {0.25, 0.25, 0.25, 0.25}))
                .isLessThan(Statistics.critical(3));
    }

    @Test
    void badSettingsAreRefused() {
        assertThatThrownBy(() -> new TournamentSelector(0, 1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new TournamentSelector(2, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new TournamentSelector(2, 1.5)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new TournamentSelector(2, Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }

    /** The selection probabilities by enumerating every ordered draw of {@code size} entrants. */
    private static double[] enumerate(double[] fitness, int size, double w) {
        int n = fitness.length;
        double[] p = new double[n];
        int total = (int) Math.pow(n, size);
        for (int code = 0; code < total; code++) {
            Integer[] e = new Integer[size];
            for (int k = 0, c = code; k < size; k++, c /= n) {
                e[k] = c % n;
            }
            java.util.Arrays.sort(e, (a, b) -> fitness[a] != fitness[b] ? Double.compare(fitness[b], fitness[a])
                    : Integer.compare(a, b));
            double rest = 1;
            for (int r = 0; r < size; r++) {
                double pr = r == size - 1 ? rest : rest * w;
                p[e[r]] += pr / total;
                rest -= pr;
            }
        }
        return p;
    }

    private static int rank(double[] fitness, int i) {
        int r = 0;
        for (double f : fitness) {
            if (f < fitness[i]) {
                r++;
            }
        }
        return r;
    }

    private static long[] frequencies(TournamentSelector s, List<Individual> pop, long seed) {
        long[] count = new long[pop.size()];
        Rng rng = Rng.seeded(seed);
        for (int i = 0; i < DRAWS; i++) {
            count[s.select(pop, rng)]++;
        }
        return count;
    }
}
