package org.evojoint.gui.limb;

import org.evojoint.constraint.Constraint;
import org.evojoint.quaternion.Vec3;

/**
 * The meshes of a {@link LimbScene}: test patterns as octahedra coloured by error, training patterns as 'x',
 * validation patterns as '+', correction arcs as ribbons (ideal dashed and dark, network solid and light, as in
 * the paper's Fig. 6) and the boundary as a tube. Sizes are in units of the sphere's radius.
 */
public final class PatternMeshes {

    /** Half-diagonal of a test pattern's octahedron. */
    public static final double POINT_SIZE = 0.013;
    /** Half-length of a training or validation cross. */
    public static final double CROSS_SIZE = 0.016;
    public static final double CROSS_WIDTH = 0.005;
    public static final double ARC_WIDTH = 0.005;
    public static final double BOUNDARY_RADIUS = 0.008;
    /** How far flat marks float above the sphere, so that its surface never hides them. */
    public static final double LIFT = 0.004;

    /** The arcs' palette: the ideal (exact) correction's colour, then the network's. */
    public static final Palette ARC_PALETTE = Palette.of(SceneColors.EXACT, SceneColors.NETWORK);
    /** The error ramp, and after it the colour of test patterns without an error. */
    public static final Palette ERROR_PALETTE = errorPaletteWithUnrated();

    private PatternMeshes() {
    }

    private static Palette errorPaletteWithUnrated() {
        Palette ramp = Palette.errorRamp();
        int[] c = new int[ramp.size() + 1];
        for (int i = 0; i < ramp.size(); i++) {
            c[i] = ramp.rgb(i);
        }
        c[ramp.size()] = SceneColors.UNRATED;
        return Palette.of(c);
    }

    /**
     * The ramp index of test pattern {@code i}: its error on the scene's scale from {@link LimbScene#minError()} to
     * {@link LimbScene#maxError()}, logarithmic when {@code log}; the unrated colour's index without a net.
     */
    public static int colorIndex(LimbScene s, int i, boolean log) {
        if (!s.hasNet()) {
            return Palette.RAMP;
        }
        Palette ramp = Palette.errorRamp();
        return log ? ramp.indexOnLog(s.error(i), s.minError(), s.maxError())
                : ramp.indexOn(s.error(i), s.minError(), s.maxError());
    }

    /**
     * Every test pattern as an octahedron coloured by its error ({@link #colorIndex}): face {@code f} is pattern
     * {@code f / 8}.
     */
    public static MeshData testPatterns(LimbScene s, boolean log) {
        int n = s.testCount();
        float[] u = new float[n];
        for (int i = 0; i < n; i++) {
            u[i] = ERROR_PALETTE.u(colorIndex(s, i, log));
        }
        return new Meshes().octahedra(s.testEndpoints(), n, u, POINT_SIZE).build();
    }

    /** The training patterns as 'x'. */
    public static MeshData trainingPatterns(LimbScene s) {
        double[] p = s.trainingEndpoints();
        return new Meshes().crosses(p, p.length / 3, true, CROSS_SIZE, CROSS_WIDTH, LIFT, 0.5f).build();
    }

    /** The validation patterns as '+'. */
    public static MeshData validationPatterns(LimbScene s) {
        double[] p = s.validationEndpoints();
        return new Meshes().crosses(p, p.length / 3, false, CROSS_SIZE, CROSS_WIDTH, LIFT, 0.5f).build();
    }

    /**
     * The correction arcs of the test patterns {@code which}: from each endpoint to its exactly corrected endpoint
     * (dashed, {@link #ARC_PALETTE} colour 0) and to its network-corrected one (solid, colour 1, only with a
     * net). A valid pattern whose corrections do not move it draws nothing.
     */
    public static MeshData arcs(LimbScene s, int[] which) {
        Meshes m = new Meshes();
        float ideal = ARC_PALETTE.u(0), net = ARC_PALETTE.u(1);
        for (int i : which) {
            Vec3 from = s.testEndpoint(i);
            m.ribbons(SphereGeometry.arc(from, s.idealEndpoint(i)), ARC_WIDTH, LIFT, true, ideal);
            if (s.hasNet()) {
                m.ribbons(SphereGeometry.arc(from, s.networkEndpoint(i)), ARC_WIDTH, LIFT / 2, false, net);
            }
        }
        return m.build();
    }

    /** The boundary as a closed tube. */
    public static MeshData boundary(LimbScene s) {
        return new Meshes().tube(s.boundary(), true, BOUNDARY_RADIUS, 6, 0.5f).build();
    }

    /** The boundary of {@code c} as a closed tube. */
    public static MeshData boundary(Constraint c) {
        return new Meshes().tube(SphereGeometry.boundary(c), true, BOUNDARY_RADIUS, 6, 0.5f).build();
    }
}
