package org.evojoint.io;

/**
 * A value that cannot be used, named by its dotted key ({@code evolution.population}, {@code nodes[3].bias}). The
 * message is one line: {@code key: problem}, or the problem alone for the whole document (an empty key).
 */
public class InvalidValueException extends InputException {

    private static final long serialVersionUID = 1L;

    private final String key;
    private final String problem;

    public InvalidValueException(String key, String problem) {
        super(key == null || key.isEmpty() ? problem : key + ": " + problem);
        this.key = key == null ? "" : key;
        this.problem = problem;
    }

    /** The dotted path of the offending key, or an empty string for the whole document. */
    public String key() {
        return key;
    }

    /** What is wrong with the value, without the key. */
    public String problem() {
        return problem;
    }
}
