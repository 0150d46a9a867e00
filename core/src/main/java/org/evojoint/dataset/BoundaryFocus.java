package org.evojoint.dataset;

import static org.evojoint.io.Checks.numberIn;

import org.evojoint.constraint.Joint;

/**
 * The {@code dataset.boundaryShare} and {@code dataset.boundaryBandDeg} keys: the training split's exact share of
 * patterns near the constraint's boundary. A pattern is near when its limb endpoint {@code q a q*} lies within
 * {@code bandDeg} of the boundary on either side (the geodesic distance to the nearest boundary point, which is
 * defined for valid and invalid endpoints alike). Only the training split is shaped: the validation and test
 * splits keep the sampler's distribution, so that the fitness and the reported errors measure the same thing
 * whatever the share. Immutable; the values validate themselves.
 *
 * @param share   in [0, 1]: the training split has exactly {@code round(share * train)} near patterns and the rest
 *                not near
 * @param bandDeg in (0, 90]: the band's half-width in degrees
 */
public record BoundaryFocus(double share, double bandDeg) {

    /** The band {@code dataset.boundaryBandDeg} defaults to, in degrees. */
    public static final double DEFAULT_BAND_DEG = 10;

    public BoundaryFocus {
        numberIn("dataset.boundaryShare", share, 0, 1);
        numberIn("dataset.boundaryBandDeg", bandDeg, 0, 90, false, true);
    }

    /** A share within the default band of {@value #DEFAULT_BAND_DEG} degrees. */
    public static BoundaryFocus of(double share) {
        return new BoundaryFocus(share, DEFAULT_BAND_DEG);
    }

    /** The near patterns a training split of {@code size} patterns has. */
    public int nearCount(int size) {
        return (int) Math.round(share * size);
    }

    /** Whether an endpoint at {@code distanceRad} (radians) from the boundary is near it. */
    public boolean isNear(double distanceRad) {
        return distanceRad <= Math.toRadians(bandDeg);
    }

    /**
     * How many patterns of {@code set} are near {@code joint}'s boundary, by the same computation the generator
     * decides with (so a generated training split counts exactly {@link #nearCount}).
     */
    public int countNear(Joint joint, PatternSet set) {
        Joint.Corrector corrector = joint.newCorrector();
        double[][] in = set.inputs();
        double[] q = new double[4], k = new double[4];
        int near = 0;
        for (int i = 0; i < set.size(); i++) {
            for (int c = 0; c < 4; c++) {
                q[c] = in[c][i];
            }
            corrector.correction(q, 0, k, 0);
            near += isNear(corrector.lastDistance()) ? 1 : 0;
        }
        return near;
    }
}
