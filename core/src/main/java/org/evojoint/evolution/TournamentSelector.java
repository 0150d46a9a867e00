package org.evojoint.evolution;

import java.util.List;

import org.evojoint.random.Rng;

/**
 * Tournament selection: draw {@code size} individuals uniformly (with replacement), rank them by fitness (ties:
 * lower index first), and pick the {@code r}-th ranked with probability {@code p (1 - p)^r}, the last one with
 * the remaining probability. {@code size = 2, p = 1} is the deterministic binary tournament; {@code p < 1}
 * gives weaker individuals a chance.
 */
public record TournamentSelector(int size, double winProbability) {

    public TournamentSelector {
        if (size < 1 || !(winProbability > 0 && winProbability <= 1)) {
            throw new IllegalArgumentException("a tournament needs size >= 1 and a win probability in (0, 1]");
        }
    }

    /** The index of the selected individual. */
    public int select(List<Individual> population, Rng rng) {
        int[] entrants = new int[size];
        for (int i = 0; i < size; i++) {
            entrants[i] = rng.nextInt(population.size());
        }
        // insertion sort by fitness descending, index ascending: size is tiny
        for (int i = 1; i < size; i++) {
            int e = entrants[i], k = i - 1;
            while (k >= 0 && better(population, e, entrants[k])) {
                entrants[k + 1] = entrants[k];
                k--;
            }
            entrants[k + 1] = e;
        }
        if (winProbability >= 1) {
            return entrants[0];
        }
        for (int r = 0; r < size - 1; r++) {
            if (rng.nextDouble() < winProbability) {
                return entrants[r];
            }
        }
        return entrants[size - 1];
    }

    private static boolean better(List<Individual> pop, int a, int b) {
        double fa = pop.get(a).fitness(), fb = pop.get(b).fitness();
        return fa > fb || (fa == fb && a < b);
    }
}
