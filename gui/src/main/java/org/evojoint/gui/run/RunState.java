package org.evojoint.gui.run;

/**
 * Where a {@link RunViewModel}'s evolution is. A run goes IDLE → RUNNING, then to COMPLETED, STOPPED or FAILED;
 * on the way it may pass PAUSING → PAUSED (back to RUNNING on resume) and STOPPING. A finished run (and IDLE)
 * can be started again.
 */
public enum RunState {
    /** Nothing started yet. */
    IDLE,
    /** The evolution is running. */
    RUNNING,
    /** A pause is asked for; it takes effect when the current generation completes. */
    PAUSING,
    /** Paused between generations, the last one checkpointed. */
    PAUSED,
    /** A stop is asked for; the trainings abandon at their next epoch. */
    STOPPING,
    /** Stopped before the last generation: the run directory resumes from its last checkpoint. */
    STOPPED,
    /** All generations ran; the best net and the summary are written. */
    COMPLETED,
    /** The run could not start or failed; see {@link RunViewModel#errorProperty()}. */
    FAILED;

    /** Whether a run in this state holds its directory (started and not yet finished). */
    public boolean isActive() {
        return this == RUNNING || this == PAUSING || this == PAUSED || this == STOPPING;
    }
}
