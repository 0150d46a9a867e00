package org.evojoint.gui.setup;

import java.util.Optional;

import org.evojoint.quaternion.Vec3;

/**
 * An orthographic view of the unit sphere, turned by {@code yawDeg} about the world's Y axis and then tilted by
 * {@code pitchDeg} about the screen's horizontal axis (a positive pitch looks down on +Y). Screen coordinates are
 * in the unit disc, x to the right and y up; the depth is positive on the hemisphere facing the viewer. Immutable.
 */
public record SphereProjection(double yawDeg, double pitchDeg) {

    /** A direction's place on the screen. */
    public record Point(double x, double y, double depth) {
        /**
         * Whether the point is on the hemisphere facing the viewer (the rim counts as front, within rounding: a rim
         * point turned by the view's rotation comes back at a depth of about -1e-17).
         */
        public boolean front() {
            return depth >= -1e-12;
        }
    }

    public SphereProjection {
        if (!Double.isFinite(yawDeg) || !Double.isFinite(pitchDeg)) {
            throw new IllegalArgumentException("a view needs finite angles, got " + yawDeg + ", " + pitchDeg);
        }
    }

    /** Where the direction {@code v} (normalised here) appears. */
    public Point project(Vec3 v) {
        Vec3 u = v.normalize();
        double cy = Math.cos(Math.toRadians(yawDeg)), sy = Math.sin(Math.toRadians(yawDeg));
        double cp = Math.cos(Math.toRadians(pitchDeg)), sp = Math.sin(Math.toRadians(pitchDeg));
        double x1 = cy * u.x() + sy * u.z();
        double z1 = -sy * u.x() + cy * u.z();
        return new Point(x1, cp * u.y() - sp * z1, sp * u.y() + cp * z1);
    }

    /**
     * The direction on the front hemisphere seen at screen point {@code (x, y)}, empty outside the disc: the
     * inverse of {@link #project} for front points.
     */
    public Optional<Vec3> unproject(double x, double y) {
        double r2 = x * x + y * y;
        if (!(r2 <= 1)) {
            return Optional.empty();
        }
        double depth = Math.sqrt(1 - r2);
        double cy = Math.cos(Math.toRadians(yawDeg)), sy = Math.sin(Math.toRadians(yawDeg));
        double cp = Math.cos(Math.toRadians(pitchDeg)), sp = Math.sin(Math.toRadians(pitchDeg));
        double y1 = cp * y + sp * depth;
        double z1 = -sp * y + cp * depth;
        return Optional.of(new Vec3(cy * x - sy * z1, y1, sy * x + cy * z1).normalize());
    }

    /** The view that shows direction {@code c} (normalised here) in the middle, facing the viewer. */
    public static SphereProjection facing(Vec3 c) {
        Vec3 u = c.normalize();
        double h = Math.hypot(u.x(), u.z());
        double yaw = h < 1e-12 ? 0 : Math.toDegrees(Math.atan2(-u.x(), u.z()));
        return new SphereProjection(yaw, Math.toDegrees(Math.atan2(u.y(), h)));
    }

    /** This view turned further: yaw added, pitch added and kept within [-90, 90] degrees. */
    public SphereProjection turned(double dYawDeg, double dPitchDeg) {
        double yaw = Math.IEEEremainder(yawDeg + dYawDeg, 360);
        return new SphereProjection(yaw, Math.max(-90, Math.min(90, pitchDeg + dPitchDeg)));
    }
}
