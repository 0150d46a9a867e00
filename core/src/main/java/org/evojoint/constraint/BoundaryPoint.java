package org.evojoint.constraint;

import org.evojoint.quaternion.Vec3;

/**
 * The point of a constraint's boundary nearest to a direction {@code u}, its geodesic distance in radians,
 * and whether it is the only nearest point (it is not, for example, for the antipode of a cone's centre).
 */
public record BoundaryPoint(Vec3 point, double distance, boolean unique) {
}
