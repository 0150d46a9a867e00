package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class NormalizeTest {

    @Test
    void zeroQuaternionIsRefused() {
        assertThatThrownBy(() -> Quaternion.of(0, 0, 0, 0).normalize())
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("cannot normalise");
    }

    @Test
    void nanAndInfiniteQuaternionsAreRefused() {
        assertThatThrownBy(() -> Quaternion.of(Double.NaN, 0, 0, 0).normalize())
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Quaternion.of(1, 0, Double.NaN, 0).normalize())
                .isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Quaternion.of(1, Double.POSITIVE_INFINITY, 0, 0).normalize())
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void zeroAndNanQuaternionsHaveNoInverse() {
        assertThatThrownBy(() -> Quaternion.of(0, 0, 0, 0).inverse()).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> Quaternion.of(0, Double.NaN, 0, 0).inverse())
                .isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void zeroAndNanVectorsHaveNoDirection() {
        assertThatThrownBy(Vec3.ZERO::normalize).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("no direction");
        assertThatThrownBy(() -> Vec3.of(Double.NaN, 1, 0).normalize()).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void normalizeScalesToUnitLength() {
        Quaternion q = Quaternion.of(1, 2, 2, 4).normalize();
        assertThat(q.w()).isCloseTo(0.2, within(1e-16));
        assertThat(q.z()).isCloseTo(0.8, within(1e-16));
        assertThat(Quaternion.of(1e-150, 0, 0, 0).normalize().w()).isEqualTo(1.0);
    }
}
