package org.evojoint.training;

/**
 * Follows a training epoch by epoch and can cancel it. {@link Trainer#train} calls {@link #epoch} once per epoch,
 * on the training thread, with the training SSE at the current parameters (before that epoch's update); the
 * values are exactly those of {@link TrainingResult#trajectory()}. Called every epoch, so keep it cheap: reading
 * a volatile flag is the intended cost.
 */
@FunctionalInterface
public interface TrainingListener {

    /**
     * Epoch {@code epoch} (0: the initial parameters) has training SSE {@code sse}. Returns whether to go on;
     * {@code false} cancels the training, which then returns at once with {@link TrainingResult#cancelled()} set.
     */
    boolean epoch(int epoch, double sse);

    /** Follows nothing and never cancels. */
    TrainingListener NONE = (epoch, sse) -> true;
}
