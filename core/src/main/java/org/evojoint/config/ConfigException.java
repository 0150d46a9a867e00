package org.evojoint.config;

/**
 * A configuration that cannot be used. The message names the offending key as a dotted path
 * ({@code dataset.train}) and says what was expected, in one line.
 */
public final class ConfigException extends IllegalArgumentException {

    private static final long serialVersionUID = 1L;

    private final String key;

    public ConfigException(String key, String problem) {
        super(key == null || key.isEmpty() ? problem : key + ": " + problem);
        this.key = key;
    }

    /** The dotted path of the offending key, or an empty string for the whole document. */
    public String key() {
        return key == null ? "" : key;
    }
}
