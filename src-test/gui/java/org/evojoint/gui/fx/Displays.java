package org.evojoint.gui.fx;

import static org.assertj.core.api.Assertions.assertThat;

import javafx.application.ConditionalFeature;
import javafx.application.Platform;

import org.junit.jupiter.api.Assumptions;

/**
 * For tests tagged {@code scene3d}, which need a real X display (Xvfb) and the es2 pipeline: skipped where there
 * is no display, unless {@code EVOJOINT_REQUIRE_DISPLAY} is set (CI sets it), where a missing display or 3D
 * support fails the test instead.
 */
public final class Displays {

    private Displays() {
    }

    /** Skips (no display, not required) or fails (required) when 3D cannot render; call before starting FX. */
    public static void assumeDisplay() {
        boolean required = System.getenv("EVOJOINT_REQUIRE_DISPLAY") != null;
        boolean present = System.getenv("DISPLAY") != null && !System.getenv("DISPLAY").isBlank();
        if (!required) {
            Assumptions.assumeTrue(present, "no X display: 3D view tests skipped (run under xvfb-run, or set "
                    + "EVOJOINT_REQUIRE_DISPLAY to make this a failure)");
        }
        assertThat(present).as("an X display (DISPLAY) for the 3D tests").isTrue();
    }

    /** After the toolkit started: 3D must be supported (it is, under Xvfb with -Dprism.forceGPU=true). */
    public static void requireScene3d() {
        assertThat(Platform.isSupported(ConditionalFeature.SCENE3D))
                .as("SCENE3D support (run with -Dprism.forceGPU=true under Xvfb)").isTrue();
    }
}
