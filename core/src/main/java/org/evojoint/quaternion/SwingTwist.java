package org.evojoint.quaternion;

/**
 * The swing-twist decomposition of a rotation about an axis {@code a}: {@code q = swing * twist}, where
 * {@code twist} rotates about {@code a} and {@code swing} rotates about an axis perpendicular to {@code a}.
 * The twist is applied first (rightmost factor), so {@code swing} alone decides where {@code a} ends up:
 * {@code q a q* = swing a swing*}.
 */
public record SwingTwist(Quaternion swing, Quaternion twist) {

    /** The signed twist angle in radians about the decomposition axis, in (-pi, pi]. */
    public double twistAngle(Vec3 axis) {
        Quaternion t = twist.canonical();
        double s = t.x() * axis.x() + t.y() * axis.y() + t.z() * axis.z();
        return 2 * Math.atan2(s, t.w());
    }
}
