package org.evojoint.evolution;

import org.evojoint.genome.BitGenome;

/** A member of a population: its genome and, once evaluated, its evaluation. */
public record Individual(BitGenome genome, Evaluation evaluation) {

    public double fitness() {
        return evaluation.fitness();
    }
}
