package org.evojoint.evolution;

/**
 * The paper's composite fitness (equation 1): {@code F = a1 / (1 + SSE) + a2 / (1 + links)} with
 * {@code a1 = 1 - a2}: model fitness from the validation SSE, complexity fitness from the number of links.
 */
public record Fitness(double regularizationWeight) {

    public Fitness {
        if (!(regularizationWeight >= 0 && regularizationWeight <= 1)) {
            throw new IllegalArgumentException("the regularization weight must be in [0, 1]");
        }
    }

    public double of(double sse, int links) {
        return (1 - regularizationWeight) / (1 + sse) + regularizationWeight / (1.0 + links);
    }
}
