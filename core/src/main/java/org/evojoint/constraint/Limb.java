package org.evojoint.constraint;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * A virtual limb of unit length with rest direction {@code a} (the paper's "limb start alignment"): the
 * orientation {@code q} puts its endpoint at {@code u = q a q*}.
 */
public record Limb(Vec3 restDirection) {

    public Limb {
        if (!restDirection.isFinite() || restDirection.norm() == 0) {
            throw new IllegalArgumentException("the limb axis " + restDirection + " is not a direction");
        }
        restDirection = restDirection.normalize();
    }

    public static Limb along(Vec3 axis) {
        return new Limb(axis);
    }

    /** The endpoint {@code q a q*} of the limb under the unit orientation {@code q}. */
    public Vec3 endpoint(Quaternion q) {
        return q.rotate(restDirection);
    }
}
