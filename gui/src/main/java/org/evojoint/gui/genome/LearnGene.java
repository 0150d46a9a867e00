package org.evojoint.gui.genome;

/**
 * A gene outside the matrix (the paper's learn and activation-template parameters), as the grid's side panel lists
 * it.
 *
 * @param name    "epochs", "initial step", "gain tanh"
 * @param bit     its first bit, -1 when the gene does not evolve (the value is then the configuration's)
 * @param bits    its width, 0 when it does not evolve
 * @param raw     the unsigned value of its bits, most significant first; -1 when it does not evolve
 * @param decoded what it decodes to, as text ("412", "0.0263")
 */
public record LearnGene(String name, int bit, int bits, int raw, String decoded) {

    public LearnGene {
        if (name == null || decoded == null || bit < -1 || bits < 0) {
            throw new IllegalArgumentException("a learn gene needs a name, a value and a bit >= -1");
        }
    }

    /** Whether the gene is in the genome (it evolves). */
    public boolean evolves() {
        return bit >= 0;
    }
}
