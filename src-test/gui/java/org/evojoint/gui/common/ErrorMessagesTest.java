package org.evojoint.gui.common;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.UncheckedIOException;

import org.evojoint.config.ConfigException;
import org.junit.jupiter.api.Test;

/** Failures in one line, as the command line words them; the test adapters run their tasks at once. */
class ErrorMessagesTest {

    @Test
    void badInputAndIoErrorsKeepTheirOwnMessage() {
        ConfigException c = new ConfigException("dataset.train", "must be at least 1, not 0");
        assertThat(ErrorMessages.of(c)).isEqualTo(c.getMessage()).contains("dataset.train");
        assertThat(ErrorMessages.of(new UncheckedIOException("cannot write x: disk full", new IOException())))
                .isEqualTo("cannot write x: disk full");
    }

    @Test
    void anythingElseIsAnInternalErrorInOneLine() {
        assertThat(ErrorMessages.of(new IllegalStateException("two\n  lines")))
                .isEqualTo("internal error: java.lang.IllegalStateException: two lines");
    }

    @Test
    void outOfMemoryIsFoundAmongTheCauses() {
        assertThat(ErrorMessages.of(new RuntimeException(new OutOfMemoryError("heap"))))
                .startsWith("out of memory").endsWith("EVOJOINT_JAVA_OPTS=-Xmx4g");
    }

    @Test
    void sameThreadAndInlineRunAtOnce() {
        StringBuilder sb = new StringBuilder();
        UiThread.sameThread().execute(() -> sb.append("ui "));
        Background.inline().execute(() -> sb.append("work"));
        assertThat(sb).hasToString("ui work");
    }
}
