package org.evojoint.experiment;

import java.util.EnumMap;
import java.util.Map;

import org.evojoint.dataset.Split;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.network.Network;

/**
 * What {@link TrainingRun} gives: the trained network, how training went and its metrics. Immutable (the
 * trajectory is copied in and out).
 *
 * @param network     the trained network
 * @param epochs      weight updates made
 * @param stopped     whether training ended because the stopping error was reached
 * @param trainingMse MSE on the training patterns at the end
 * @param hidden      hidden nodes
 * @param links       links
 * @param seconds     wall time of the training
 * @param metrics     the network's metrics on every non-empty split of the dataset
 * @param trajectory  training SSE before the first update and after each update ({@code epochs + 1} values)
 */
public record TrainingSummary(Network network, int epochs, boolean stopped, double trainingMse, int hidden, int links,
                              double seconds, Map<Split, ErrorReport> metrics, double[] trajectory) {

    public TrainingSummary {
        EnumMap<Split, ErrorReport> m = new EnumMap<>(Split.class);
        m.putAll(metrics);
        metrics = java.util.Collections.unmodifiableMap(m);
        trajectory = trajectory.clone();
    }

    @Override
    public double[] trajectory() {
        return trajectory.clone();
    }
}
