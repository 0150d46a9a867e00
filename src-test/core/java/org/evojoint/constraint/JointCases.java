package org.evojoint.constraint;

import java.util.List;
import java.util.Random;

import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;

/** The joints the correction properties run on: 20-degree cones and the irregular concave star. */
final class JointCases {

    private JointCases() {
    }

    /** A named joint, and the radius of a cap about its centre that holds all of its valid region. */
    record JointCase(String name, Joint joint, double capRadius) {
        @Override
        public String toString() {
            return name;
        }

        Constraint constraint() {
            return joint.constraint();
        }

        Vec3 rest() {
            return joint.limb().restDirection();
        }

        /**
         * A random valid orientation: an endpoint drawn from the cap (rejection-sampled against {@code contains})
         * reached by a pure swing, then a random twist about the rest direction applied first.
         */
        Quaternion validOrientation(Random rnd) {
            Vec3 c = constraint().center();
            for (int i = 0; i < 10_000; i++) {
                double colat = Math.acos(1 - rnd.nextDouble() * (1 - Math.cos(capRadius)));
                Vec3 u = Sampling.direction(c, colat, rnd.nextDouble() * 2 * Math.PI);
                if (constraint().contains(u)) {
                    Quaternion twist = Quaternion.fromAxisAngle(rest(), (rnd.nextDouble() * 2 - 1) * Math.PI);
                    return Quaternion.between(rest(), u).multiply(twist);
                }
            }
            throw new IllegalStateException("no valid endpoint found for " + name);
        }
    }

    static final List<JointCase> ALL = List.of(
            new JointCase("cone 20 about Y, limb Y",
                    new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(Vec3.Y, 20)), Math.toRadians(20)),
            new JointCase("cone 20 about an oblique axis, limb along it",
                    new Joint(Limb.along(Shapes.OBLIQUE), ConeConstraint.ofDegrees(Shapes.OBLIQUE, 20)),
                    Math.toRadians(20)),
            new JointCase("cone 20 about Y, limb X",
                    new Joint(Limb.along(Vec3.X), ConeConstraint.ofDegrees(Vec3.Y, 20)), Math.toRadians(20)),
            new JointCase("irregular star about Y, limb Y",
                    new Joint(Limb.along(Vec3.Y), PolygonConstraint.of(Vec3.Y, Shapes.irregularStar(Vec3.Y))),
                    Math.toRadians(101)),
            new JointCase("irregular star about an oblique axis, limb along it",
                    new Joint(Limb.along(Shapes.OBLIQUE),
                            PolygonConstraint.of(Shapes.OBLIQUE, Shapes.irregularStar(Shapes.OBLIQUE))),
                    Math.toRadians(101)),
            new JointCase("complement of the irregular star, limb Z",
                    new Joint(Limb.along(Vec3.Z),
                            PolygonConstraint.of(Shapes.OBLIQUE.negate(), Shapes.irregularStar(Shapes.OBLIQUE))),
                    Math.PI));
}
