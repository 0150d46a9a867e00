package org.evojoint.gui.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Test;

/** The application's ticker repeats until cancelled, on a daemon thread. */
class DaemonTickerTest {

    @Test
    void ticksRepeatOnADaemonThreadUntilCancelled() throws Exception {
        CountDownLatch three = new CountDownLatch(3);
        AtomicInteger ticks = new AtomicInteger();
        boolean[] daemon = new boolean[1];
        Runnable cancel = Ticker.daemon().every(Duration.ofMillis(5), () -> {
            daemon[0] = Thread.currentThread().isDaemon();
            ticks.incrementAndGet();
            three.countDown();
        });
        assertThat(three.await(30, TimeUnit.SECONDS)).isTrue();
        cancel.run();
        Thread.sleep(50); // a tick under way when cancelled may still end
        int after = ticks.get();
        Thread.sleep(100);

        assertThat(ticks.get()).isEqualTo(after);
        assertThat(daemon[0]).isTrue();
    }
}
