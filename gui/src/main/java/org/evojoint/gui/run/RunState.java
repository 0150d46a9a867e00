package org.evojoint.gui.run;

/**
 * Where a {@link RunViewModel}'s evolution is. A run started here goes IDLE → RUNNING, then to COMPLETED, STOPPED
 * or FAILED; on the way it may pass PAUSING → PAUSED (back to RUNNING on resume) and STOPPING. A run directory
 * opened from disk goes to FOLLOWING while it is incomplete, then to COMPLETED when it completes (or at once, when it
 * was complete), or to FAILED when it is not a run. Every state that is not {@link #isActive() active} may start,
 * continue or open a run; a FOLLOWING or STOPPED run may be continued.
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
    /**
     * An incomplete run directory opened from disk, read again every second: another process (a CLI
     * {@code evolve}) may be writing it, or it was stopped and waits to be continued.
     */
    FOLLOWING,
    /** All generations ran; the best net and the summary are written. */
    COMPLETED,
    /** The run could not start or failed, or what was opened is not a run; see {@link RunViewModel#errorProperty()}. */
    FAILED;

    /** Whether a run in this state holds its directory (started here and not yet finished). */
    public boolean isActive() {
        return this == RUNNING || this == PAUSING || this == PAUSED || this == STOPPING;
    }
}
