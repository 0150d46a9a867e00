package org.evojoint.constraint;

import org.evojoint.io.InputException;

/** A constraint definition that describes no usable region (a degenerate cone or polygon). */
public final class InvalidConstraintException extends InputException {

    private static final long serialVersionUID = 1L;

    public InvalidConstraintException(String message) {
        super(message);
    }
}
