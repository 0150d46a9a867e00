package org.evojoint.config;

import org.evojoint.io.InvalidValueException;

/**
 * A configuration that cannot be used. The message names the offending key as a dotted path
 * ({@code dataset.train}) and says what was expected, in one line. {@link ConfigReader} reports every problem of a
 * configuration as one, whichever value found it.
 */
public final class ConfigException extends InvalidValueException {

    private static final long serialVersionUID = 1L;

    public ConfigException(String key, String problem) {
        super(key, problem);
    }

    /** {@code e} as a configuration problem at the same key, with the same message. */
    public static ConfigException of(InvalidValueException e) {
        if (e instanceof ConfigException c) {
            return c;
        }
        ConfigException c = new ConfigException(e.key(), e.problem());
        c.setStackTrace(e.getStackTrace());
        return c;
    }
}
