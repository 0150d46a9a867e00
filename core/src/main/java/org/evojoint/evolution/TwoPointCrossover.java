package org.evojoint.evolution;

import org.evojoint.genome.BitGenome;
import org.evojoint.random.Rng;

/**
 * Standard two-point crossover on the linearised genome: two distinct cut points {@code a < b} drawn uniformly
 * from {@code 0 .. L}; the children swap the segment {@code [a, b)}. Acting on the whole bit string (rather than
 * exchanging matrix rows and columns as the original Miller encoding does) has a more global effect.
 */
public final class TwoPointCrossover {

    private TwoPointCrossover() {
    }

    /** The cut points {@code {a, b}}, {@code 0 <= a < b <= length}; {@code length} must be at least 1. */
    public static int[] cutPoints(int length, Rng rng) {
        int a = rng.nextInt(length + 1);
        int b = rng.nextInt(length);
        if (b >= a) {
            b++;
        }
        return a < b ? new int[] {a, b} : new int[] {b, a};
    }

    /** The two children of {@code x} and {@code y} for the given cut points. */
    public static BitGenome[] cross(BitGenome x, BitGenome y, int[] cuts) {
        BitGenome.Builder cx = x.toBuilder(), cy = y.toBuilder();
        for (int i = cuts[0]; i < cuts[1]; i++) {
            cx.set(i, y.get(i));
            cy.set(i, x.get(i));
        }
        return new BitGenome[] {cx.build(), cy.build()};
    }
}
