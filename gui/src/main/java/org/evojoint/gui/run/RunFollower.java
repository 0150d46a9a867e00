package org.evojoint.gui.run;

import java.nio.file.Path;
import java.time.Duration;
import java.util.function.BiConsumer;
import java.util.function.Consumer;

import org.evojoint.gui.common.Background;
import org.evojoint.gui.common.ErrorMessages;
import org.evojoint.gui.common.UiThread;

/**
 * Reads one run directory now and again at every tick, on the background, and hands each read to the UI thread:
 * the mechanics of following a run, without what the reads mean. One read at a time (a tick while one is under
 * way is skipped); after {@link #stop()} nothing more is handed over, even of a read already under way. Used on
 * the UI thread.
 */
final class RunFollower {

    /** How often a followed directory is read again. */
    static final Duration PERIOD = Duration.ofSeconds(1);

    private final UiThread ui;
    private final Background background;
    private final Ticker ticker;
    private int id;                      // reads of an earlier follow are dropped
    private boolean reading;
    private Runnable cancel = () -> { };

    RunFollower(UiThread ui, Background background, Ticker ticker) {
        this.ui = ui;
        this.background = background;
        this.ticker = ticker;
    }

    /**
     * Stops following what was followed, reads {@code dir} and then reads it again at each tick until
     * {@link #stop()}. Each read reaches {@code shown}, or {@code failed} with its one-line message and whether it
     * was the first read.
     */
    void follow(Path dir, Consumer<RunSnapshot> shown, BiConsumer<Boolean, String> failed) {
        stop();
        int me = ++id;
        read(me, dir, true, shown, failed);
        if (me == id) { // the first read (inline in tests) may have stopped it already
            cancel = ticker.every(PERIOD, () -> ui.execute(() -> {
                if (me == id && !reading) {
                    read(me, dir, false, shown, failed);
                }
            }));
        }
    }

    /** Drops every read under way and cancels the ticks. */
    void stop() {
        id++;
        reading = false;
        cancel.run();
        cancel = () -> { };
    }

    private void read(int me, Path dir, boolean first, Consumer<RunSnapshot> shown,
                      BiConsumer<Boolean, String> failed) {
        reading = true;
        background.execute(() -> {
            RunSnapshot snap;
            try {
                snap = RunSnapshot.read(dir);
            } catch (RuntimeException | OutOfMemoryError e) {
                String message = ErrorMessages.of(e);
                ui.execute(() -> handOver(me, () -> failed.accept(first, message)));
                return;
            }
            ui.execute(() -> handOver(me, () -> shown.accept(snap)));
        });
    }

    private void handOver(int me, Runnable r) {
        if (me == id) {
            reading = false;
            r.run();
        }
    }
}
