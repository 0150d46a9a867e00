package org.evojoint.gui.limb;

/**
 * The colours of the 3D views as one-dimensional palettes: a mesh's texture coordinate {@code u} picks a colour,
 * so that thousands of differently coloured markers are one mesh with one material. The view turns a palette into
 * a 1-pixel-high image ({@link #argb}); the models only compute {@code u}.
 *
 * <p>The error palette is viridis: dark (low error) to light (high error), as the paper shades Figs. 7 and 8,
 * perceptually even and readable for colour-blind users. Each colour is sampled at its texel's centre, so that
 * interpolation between texels never mixes neighbouring colours.
 */
public final class Palette {

    /** Texels of the error ramp. */
    public static final int RAMP = 256;

    // viridis at 0, 1/8, ..., 1 (matplotlib's table), interpolated linearly between
    private static final int[] VIRIDIS = {0x440154, 0x46327e, 0x365c8d, 0x277f8e, 0x1fa187, 0x4ac16d, 0xa0da39,
        0xd0e11c, 0xfde725};

    private final int[] rgb;

    private Palette(int[] rgb) {
        this.rgb = rgb;
    }

    /** The error ramp of {@link #RAMP} colours, dark to light. */
    public static Palette errorRamp() {
        int[] c = new int[RAMP];
        for (int i = 0; i < RAMP; i++) {
            c[i] = viridis(i / (double) (RAMP - 1));
        }
        return new Palette(c);
    }

    /** A palette of the given {@code 0xRRGGBB} colours, one texel each. */
    public static Palette of(int... rgb) {
        if (rgb.length == 0) {
            throw new IllegalArgumentException("a palette needs at least one colour");
        }
        return new Palette(rgb.clone());
    }

    /** Viridis at {@code t} in [0, 1], as {@code 0xRRGGBB}. */
    static int viridis(double t) {
        double x = Math.max(0, Math.min(1, t)) * (VIRIDIS.length - 1);
        int i = Math.min((int) x, VIRIDIS.length - 2);
        double f = x - i;
        int a = VIRIDIS[i], b = VIRIDIS[i + 1];
        int r = (int) Math.round(((a >> 16) & 255) * (1 - f) + ((b >> 16) & 255) * f);
        int g = (int) Math.round(((a >> 8) & 255) * (1 - f) + ((b >> 8) & 255) * f);
        int bl = (int) Math.round((a & 255) * (1 - f) + (b & 255) * f);
        return (r << 16) | (g << 8) | bl;
    }

    public int size() {
        return rgb.length;
    }

    /** Colour {@code i} as {@code 0xRRGGBB}. */
    public int rgb(int i) {
        return rgb[i];
    }

    /** Colour {@code i} as opaque {@code 0xAARRGGBB}, for an image. */
    public int argb(int i) {
        return 0xff000000 | rgb[i];
    }

    /** The texture coordinate of colour {@code i}: its texel's centre. */
    public float u(int i) {
        if (i < 0 || i >= rgb.length) {
            throw new IndexOutOfBoundsException("colour " + i + " of a palette of " + rgb.length);
        }
        return (float) ((i + 0.5) / rgb.length);
    }

    /** The colour index whose texel holds {@code u}. */
    public int index(float u) {
        return Math.max(0, Math.min(rgb.length - 1, (int) Math.floor(u * rgb.length)));
    }

    /**
     * The ramp index of {@code value} on the scale {@code [min, max]}, clamped to it; every value maps to the
     * middle colour when the scale is a single value.
     */
    public int indexOn(double value, double min, double max) {
        if (!(max > min)) {
            return rgb.length / 2;
        }
        double t = (value - min) / (max - min);
        return Math.max(0, Math.min(rgb.length - 1, (int) Math.floor(t * rgb.length)));
    }

    /** Values at or below this count as this on a logarithmic scale (an error of 0 has no logarithm). */
    public static final double LOG_FLOOR = 1e-6;

    /**
     * The ramp index of {@code value} on the logarithmic scale {@code [min, max]} (both raised to
     * {@link #LOG_FLOOR}), clamped to it: equal ratios get equal steps of colour, so that a few large errors do not
     * crowd every other pattern into the darkest colour.
     */
    public int indexOnLog(double value, double min, double max) {
        double lo = Math.log(Math.max(min, LOG_FLOOR)), hi = Math.log(Math.max(max, LOG_FLOOR));
        return indexOn(Math.log(Math.max(value, LOG_FLOOR)), lo, hi);
    }
}
