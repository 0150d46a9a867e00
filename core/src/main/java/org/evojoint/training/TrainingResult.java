package org.evojoint.training;

/**
 * The outcome of training one network. Immutable: the arrays are copied in and out.
 *
 * @param params      the trained parameter vector
 * @param epochs      weight updates made
 * @param sse         training SSE at the trained parameters
 * @param mse         {@code sse / (patterns * outputs)}
 * @param stopped     whether training ended because the MSE reached the stopping error
 * @param cancelled   whether a {@link TrainingListener} cancelled it
 * @param trajectory  training SSE before the first update and after each update ({@code epochs + 1} values)
 */
public record TrainingResult(double[] params, int epochs, double sse, double mse, boolean stopped, boolean cancelled,
                             double[] trajectory) {

    public TrainingResult {
        params = params.clone();
        trajectory = trajectory.clone();
    }

    @Override
    public double[] params() {
        return params.clone();
    }

    @Override
    public double[] trajectory() {
        return trajectory.clone();
    }
}
