package org.evojoint.constraint;

/**
 * A reusable, mutable result holder for {@link Constraint#nearestBoundary(double, double, double,
 * BoundaryQuery)}, so that hot loops (dataset generation, correction benchmarks) allocate nothing. One holder
 * per thread; the immutable {@link BoundaryPoint} is the value to keep.
 */
public final class BoundaryQuery {

    /** The nearest boundary point (unit). */
    public double x, y, z;
    /** Its geodesic distance in radians from the queried direction. */
    public double distance;
    /** Whether that nearest point is unique (within {@link Constraint#TIE_TOLERANCE}). */
    public boolean unique;

    double[] scratch = new double[0];

    double[] scratch(int n) {
        if (scratch.length < n) {
            scratch = new double[n];
        }
        return scratch;
    }

    void set(double x, double y, double z, double distance, boolean unique) {
        this.x = x;
        this.y = y;
        this.z = z;
        this.distance = distance;
        this.unique = unique;
    }
}
