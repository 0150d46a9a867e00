package org.evojoint.io;

/**
 * An input that cannot be used: a configuration value, a file, a constraint, a dataset request. Front ends report
 * it as bad input, in one line; any other exception escaping from core is a bug and is reported as one.
 *
 * <p>It is an {@link IllegalArgumentException} because the values that validate themselves throw it from their
 * constructors, where that is the convention; it is a type of its own so that a bug (a bare
 * {@code IllegalArgumentException}) is never mistaken for bad input.
 */
public abstract class InputException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    protected InputException(String message) {
        super(message);
    }

    protected InputException(String message, Throwable cause) {
        super(message, cause);
    }
}
