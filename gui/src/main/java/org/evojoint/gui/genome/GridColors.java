package org.evojoint.gui.genome;

import javafx.scene.paint.Color;

/** The genome grid's palette: one colour per cell state, and the same hue lightened for cells that are introns. */
public final class GridColors {

    public static final Color BACKGROUND = Color.web("#fafafa");
    public static final Color GRID_LINE = Color.web("#d4d4d4");
    public static final Color BLOCK_LINE = Color.web("#505050");
    public static final Color HOVER = Color.web("#d7301f");
    public static final Color LINK_ON = Color.web("#1b4f9c");
    public static final Color LINK_OFF = Color.WHITE;
    public static final Color FIXED_LINK = Color.web("#2a7f62");
    public static final Color INPUT = Color.web("#8c8c8c");
    public static final Color UNEXPRESSED_NODE = Color.WHITE;
    /** By activation index 1, 2, 3 (logistic, tanh, identity). */
    private static final Color[] ACTIVATION = {Color.web("#e08214"), Color.web("#8073ac"), Color.web("#5aae61")};

    /** How far towards white an intron's colour is moved. */
    private static final double DIM = 0.7;
    /** The dimmed colours, made once: the grid asks for one per cell, half a million for a thousand hidden nodes. */
    private static final Color LINK_ON_DIM = dim(LINK_ON), LINK_OFF_DIM = dim(LINK_OFF),
            FIXED_LINK_DIM = dim(FIXED_LINK), INPUT_DIM = dim(INPUT), UNEXPRESSED_DIM = dim(UNEXPRESSED_NODE);
    private static final Color[] ACTIVATION_DIM = {dim(ACTIVATION[0]), dim(ACTIVATION[1]), dim(ACTIVATION[2])};

    private GridColors() {
    }

    /** The fill of {@code c}, or null for cells left blank (above the diagonal, impossible links). */
    public static Color fill(GridCell c) {
        boolean bright = c.expressed();
        switch (c.kind()) {
            case LINK:
                return c.on() ? (bright ? LINK_ON : LINK_ON_DIM) : (bright ? LINK_OFF : LINK_OFF_DIM);
            case FIXED_LINK:
                return bright ? FIXED_LINK : FIXED_LINK_DIM;
            case INPUT:
                return bright ? INPUT : INPUT_DIM;
            case NODE:
                int i = c.value();
                if (i <= 0 || i > ACTIVATION.length) {
                    return bright ? UNEXPRESSED_NODE : UNEXPRESSED_DIM;
                }
                return bright ? ACTIVATION[i - 1] : ACTIVATION_DIM[i - 1];
            default:
                return null;
        }
    }

    /** The colour of activation index {@code index} (0: not expressed). */
    public static Color activation(int index) {
        return index <= 0 || index > ACTIVATION.length ? UNEXPRESSED_NODE : ACTIVATION[index - 1];
    }

    /** {@code c} moved towards white, for what does not reach the phenotype; white and light greys get darker. */
    public static Color dim(Color c) {
        if (c.getBrightness() > 0.97 && c.getSaturation() < 0.05) {
            return Color.web("#e6e6e6");
        }
        return c.interpolate(Color.WHITE, DIM);
    }
}
