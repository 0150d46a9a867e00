package org.evojoint.gui.run;

/** One point of a training curve: the training SSE before update {@code epoch} (epoch 0: the initial network). */
public record EpochPoint(int epoch, double sse) {

    public EpochPoint {
        if (epoch < 0) {
            throw new IllegalArgumentException("an epoch is >= 0, not " + epoch);
        }
    }
}
