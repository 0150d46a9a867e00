package org.evojoint.training;

/**
 * The outcome of training one network.
 *
 * @param params      the trained parameter vector
 * @param epochs      weight updates made
 * @param sse         training SSE at the trained parameters
 * @param mse         {@code sse / (patterns * outputs)}
 * @param stopped     whether training ended because the MSE reached the stopping error
 * @param trajectory  training SSE before the first update and after each update ({@code epochs + 1} values)
 */
public record TrainingResult(double[] params, int epochs, double sse, double mse, boolean stopped,
                             double[] trajectory) {
}
