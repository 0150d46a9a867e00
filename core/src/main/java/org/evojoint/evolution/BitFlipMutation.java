package org.evojoint.evolution;

import org.evojoint.genome.BitGenome;
import org.evojoint.random.Rng;

/** Flips each bit independently with probability {@code rate}. */
public record BitFlipMutation(double rate) {

    public BitFlipMutation {
        if (!(rate >= 0 && rate <= 1)) {
            throw new IllegalArgumentException("the mutation rate must be in [0, 1], got " + rate);
        }
    }

    public BitGenome mutate(BitGenome g, Rng rng) {
        BitGenome.Builder b = g.toBuilder();
        for (int i = 0; i < g.length(); i++) {
            if (rng.nextDouble() < rate) {
                b.flip(i);
            }
        }
        return b.build();
    }
}
