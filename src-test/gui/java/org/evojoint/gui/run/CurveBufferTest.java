package org.evojoint.gui.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import org.junit.jupiter.api.Test;

/** The training curve's buffer: one batch asked for at a time, the latest training followed. */
class CurveBufferTest {

    @Test
    void oneBatchIsAskedForUntilItIsTaken() {
        CurveBuffer b = new CurveBuffer();
        assertThat(b.add(0, 2, 0, 9.0)).isTrue();
        assertThat(b.add(0, 2, 1, 8.0)).isFalse(); // the batch asked for takes it too
        assertThat(b.take()).isEqualTo(new CurveBuffer.Batch(List.of(new EpochPoint(0, 9.0), new EpochPoint(1, 8.0)),
                true));
        assertThat(b.add(0, 2, 2, 7.0)).isTrue();
        assertThat(b.take()).isEqualTo(new CurveBuffer.Batch(List.of(new EpochPoint(2, 7.0)), false));
        assertThat(b.take()).isEqualTo(new CurveBuffer.Batch(List.of(), false));
    }

    @Test
    void theTrainingStartedLastIsFollowed() {
        CurveBuffer b = new CurveBuffer();
        b.add(0, 1, 0, 5.0);
        b.add(0, 1, 1, 4.0);
        b.add(0, 3, 0, 6.0); // another worker starts individual 3: the curve restarts with it
        b.add(0, 1, 2, 3.0); // individual 1's later epochs are dropped
        b.add(0, 3, 1, 5.5);

        assertThat(b.take()).isEqualTo(new CurveBuffer.Batch(List.of(new EpochPoint(0, 6.0), new EpochPoint(1, 5.5)),
                true));
    }
}
