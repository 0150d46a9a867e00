package org.evojoint.constraint;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * The exact correction of an orientation {@code q}: what the networks learn.
 *
 * @param valid     whether {@code q} satisfies the constraint
 * @param unique    whether the nearest boundary point (hence the correction of an invalid {@code q}) is unique
 * @param correction {@code k}: the identity when valid, otherwise the minimal rotation taking the endpoint to
 *                  its nearest boundary point, with {@code w >= 0}
 * @param corrected {@code q' = k q}, the valid orientation nearest to {@code q} in SO(3); on {@code q}'s side of
 *                  the hypersphere ({@code <q', q> = k.w >= 0})
 * @param endpoint  the limb endpoint {@code u = q a q*}
 * @param boundary  the nearest boundary point of {@code u}
 * @param distance  the geodesic distance in radians from {@code u} to the boundary (for an invalid {@code q},
 *                  the rotation angle of {@code k})
 */
public record Correction(boolean valid, boolean unique, Quaternion correction, Quaternion corrected,
                         Vec3 endpoint, Vec3 boundary, double distance) {

    /** The angle in radians by which the correction turns (0 when valid). */
    public double angle() {
        return correction.rotationAngle();
    }
}
