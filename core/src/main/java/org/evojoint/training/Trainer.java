package org.evojoint.training;

import java.util.Arrays;

import org.evojoint.dataset.PatternSet;
import org.evojoint.network.BatchKernel;
import org.evojoint.network.Topology;

/**
 * Full-batch RPROP training of one topology. Each epoch computes the gradient of {@code SSE / 2} over all
 * training patterns, then updates every parameter. Training stops when the stopping measure of the training
 * error at the current parameters is at or below the stopping error (checked before updating), or after the
 * epoch limit.
 *
 * <p>A trainer holds only its settings; every {@link #train} call has its own RPROP state, so trainers can be
 * used from several threads.
 */
public final class Trainer {

    private final RpropSettings rprop;
    private final double stopError;
    private final StopMeasure stopMeasure;

    public Trainer(RpropSettings rprop, double stopError, StopMeasure stopMeasure) {
        this.rprop = rprop;
        this.stopError = stopError;
        this.stopMeasure = stopMeasure;
    }

    public RpropSettings rprop() {
        return rprop;
    }

    /**
     * Trains from {@code initial} (not modified) for at most {@code maxEpochs} epochs, with RPROP's initial step
     * {@code initialStep}.
     */
    public TrainingResult train(Topology t, double[] initial, PatternSet data, int maxEpochs, double initialStep) {
        return train(t, initial, data, maxEpochs, initialStep, TrainingListener.NONE);
    }

    /**
     * Trains like {@link #train(Topology, double[], PatternSet, int, double)}, telling {@code listener} every
     * epoch's SSE; when it cancels, training ends with the parameters of that epoch (not updated) and the result
     * says {@code cancelled}.
     */
    public TrainingResult train(Topology t, double[] initial, PatternSet data, int maxEpochs, double initialStep,
                                TrainingListener listener) {
        if (data.isEmpty()) {
            throw new IllegalArgumentException("there are no training patterns");
        }
        BatchKernel kernel = new BatchKernel(t);
        double[] w = initial.clone();
        double[] grad = new double[w.length];
        Rprop update = new Rprop(rprop.withInitialStep(initialStep), w.length);
        double denom = (double) data.size() * t.outputCount();
        double[] traj = new double[maxEpochs + 1];
        int epoch = 0;
        boolean stopped = false, cancelled = false;
        double sse;
        while (true) {
            boolean last = epoch == maxEpochs;
            // the last pass needs no gradient; both passes accumulate the SSE identically
            sse = last ? kernel.sse(w, data) : kernel.gradient(w, data, grad);
            traj[epoch] = sse;
            if (!listener.epoch(epoch, sse)) {
                cancelled = true;
                break;
            }
            if (stopMeasure.of(sse, data.size(), t.outputCount()) <= stopError) {
                stopped = true;
                break;
            }
            if (last || !Double.isFinite(sse)) {
                break;
            }
            update.update(w, grad, sse);
            epoch++;
        }
        return new TrainingResult(w, epoch, sse, sse / denom, stopped, cancelled,
                Arrays.copyOf(traj, epoch + 1));
    }
}
