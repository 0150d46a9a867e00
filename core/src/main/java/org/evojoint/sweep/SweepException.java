package org.evojoint.sweep;

import org.evojoint.io.InputException;

/** A sweep, a shard specification or a set of shard directories that cannot be used; the message is one line. */
public final class SweepException extends InputException {

    private static final long serialVersionUID = 1L;

    public SweepException(String message) {
        super(message);
    }
}
