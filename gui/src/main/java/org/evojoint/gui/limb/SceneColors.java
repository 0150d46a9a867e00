package org.evojoint.gui.limb;

/**
 * The fixed colours of the 3D views, as {@code 0xRRGGBB} (the views turn them into paints). Chosen to stay apart
 * from the error ramp ({@link Palette#errorRamp()}, purple to yellow) and from each other on the light background.
 */
public final class SceneColors {

    /** The constraint boundary. */
    public static final int BOUNDARY = 0xd62728;
    /** The limb as posed (or a track's raw orientation). */
    public static final int RAW = 0x3a3a3a;
    /** The exactly corrected limb, and the ideal correction arcs (the paper's dark dashed lines). */
    public static final int EXACT = 0x1b5e20;
    /** The network-corrected limb, and the network's correction arcs (the paper's light solid lines). */
    public static final int NETWORK = 0xff8c1a;
    /** Training patterns ('x'). */
    public static final int TRAINING = 0x1f77b4;
    /** Validation patterns ('+'). */
    public static final int VALIDATION = 0xc2185b;
    /** Test patterns when no network has corrected them (no error to colour by). */
    public static final int UNRATED = 0x7f7f7f;
    /** Behind everything. */
    public static final int BACKGROUND = 0xf2f2f2;

    private SceneColors() {
    }
}
