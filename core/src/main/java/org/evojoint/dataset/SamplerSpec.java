package org.evojoint.dataset;

import java.util.List;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Constraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.io.Checks;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Labeled;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * How orientations are drawn. All samplers produce unit quaternions; given the same generator state they
 * consume the same number of draws per sample, so streams stay aligned. Immutable; the values validate themselves
 * (messages name the {@code dataset} key).
 */
public sealed interface SamplerSpec {

    /** The kinds of sampler, as {@code dataset.sampler} names them. */
    enum Kind implements Labeled {
        SWING("swing"), SWING_TWIST("swing-twist"), UNIFORM("uniform"), PAPER("paper");

        private final String label;

        Kind(String label) {
            this.label = label;
        }

        @Override
        public String label() {
            return label;
        }

        public static Kind fromLabel(String label) {
            return Labeled.fromLabel(Kind.class, label);
        }

        /** Every label, in declaration order. */
        public static List<String> labels() {
            return Labeled.labels(values());
        }
    }

    Kind kind();

    /** The name used in configuration files. */
    default String label() {
        return kind().label();
    }

    /**
     * Writes one orientation into {@code out[0..3]} for a limb with unit rest direction {@code a}.
     */
    void sample(Rng rng, Vec3 a, double[] out);

    /**
     * Writes one orientation into {@code out[0..3]} for {@code joint}: the same as {@link #sample(Rng, Vec3,
     * double[])} with the joint's rest direction, except for samplers whose range follows the constraint.
     */
    default void sample(Rng rng, Joint joint, double[] out) {
        sample(rng, joint.limb().restDirection(), out);
    }

    /**
     * Endpoints uniform on the sphere; {@code q} is the minimal rotation from the rest direction to the
     * endpoint (pure swing, {@code w >= 0}). Every {@code q} has zero component along the rest direction,
     * which is why one principal component of these datasets has eigenvalue zero.
     */
    record Swing() implements SamplerSpec {
        @Override
        public Kind kind() {
            return Kind.SWING;
        }

        @Override
        public void sample(Rng rng, Vec3 a, double[] out) {
            double z = 2 * rng.nextDouble() - 1; // Archimedes: z uniform gives a uniform point on the sphere
            double phi = 2 * Math.PI * rng.nextDouble();
            double r = Math.sqrt(Math.max(0, 1 - z * z));
            QuaternionArrays.between(a.x(), a.y(), a.z(), r * Math.cos(phi), r * Math.sin(phi), z, out, 0);
        }
    }

    /**
     * A {@link Swing} preceded by a twist about the rest direction, uniform in
     * {@code [minDeg, maxDeg]}: {@code q = swing twist}. The endpoint distribution is the swing sampler's.
     */
    record SwingTwist(double minDeg, double maxDeg) implements SamplerSpec {
        public SwingTwist {
            if (!(minDeg >= -180 && maxDeg <= 180 && minDeg <= maxDeg)) {
                throw new InvalidValueException("dataset.twistRangeDeg", "must satisfy -180 <= min <= max <= 180, got ["
                        + Checks.format(minDeg) + ", " + Checks.format(maxDeg) + "]");
            }
        }

        @Override
        public Kind kind() {
            return Kind.SWING_TWIST;
        }

        @Override
        public void sample(Rng rng, Vec3 a, double[] out) {
            new Swing().sample(rng, a, out);
            double half = Math.toRadians(minDeg + (maxDeg - minDeg) * rng.nextDouble()) / 2;
            double s = Math.sin(half);
            QuaternionArrays.multiply(out[0], out[1], out[2], out[3],
                    Math.cos(half), a.x() * s, a.y() * s, a.z() * s, out, 0);
        }
    }

    /** Rotations uniform on SO(3) (Shoemake's method), on both hemispheres. */
    record Uniform() implements SamplerSpec {
        @Override
        public Kind kind() {
            return Kind.UNIFORM;
        }

        @Override
        public void sample(Rng rng, Vec3 a, double[] out) {
            double u1 = rng.nextDouble(), u2 = rng.nextDouble(), u3 = rng.nextDouble();
            double r1 = Math.sqrt(1 - u1), r2 = Math.sqrt(u1);
            double t1 = 2 * Math.PI * u2, t2 = 2 * Math.PI * u3;
            out[0] = r2 * Math.cos(t2);
            out[1] = r1 * Math.sin(t1);
            out[2] = r1 * Math.cos(t1);
            out[3] = r2 * Math.sin(t2);
        }
    }

    /**
     * evojoint's construction of the paper's datasets, which the paper does not write down (the evidence is in
     * docs/paper-datasets.md): the virtual limb swings from its rest direction {@code a} about an axis {@code n}
     * perpendicular to it, uniform in azimuth, by an angle {@code theta} uniform in {@code [0, span * extent]}
     * (capped at 360 degrees), where {@code extent} is the constraint's angular size ({@link #extentRad}), and
     * {@code q = (cos theta/2, sin theta/2 n)}. Angles are uniform, not areas, so with the default span of 2 half
     * the draws are valid for radii up to 120 degrees: the joint simulation balances itself. Swings past 180
     * degrees have {@code w < 0}, the other side of the hypersphere, which span 2 reaches only above a 90-degree
     * radius. Every {@code q} has zero component along {@code a}, so the fourth principal component is zero.
     *
     * @param span the largest swing as a multiple of the constraint's extent, in (0, {@link #MAX_SPAN}]
     *             ({@code dataset.swingSpan})
     */
    record Paper(double span) implements SamplerSpec {
        /** Swings up to twice the radius. */
        public static final double DEFAULT_SPAN = 2;
        /** Largest span accepted; beyond 360 degrees the swing is capped anyway. */
        public static final double MAX_SPAN = 8;

        public Paper {
            Checks.numberIn("dataset.swingSpan", span, 0, MAX_SPAN, false, true);
        }

        @Override
        public Kind kind() {
            return Kind.PAPER;
        }

        /** Refused: the swing range follows the constraint, so this sampler needs the joint. */
        @Override
        public void sample(Rng rng, Vec3 a, double[] out) {
            throw new IllegalStateException("the paper sampler's swing range follows the constraint;"
                    + " sample with the joint");
        }

        @Override
        public void sample(Rng rng, Joint joint, double[] out) {
            sample(rng, joint.limb().restDirection(), maxSwingRad(joint.constraint()), out);
        }

        /** The largest swing for {@code constraint}: {@code span * extent}, at most {@code 2 pi}. */
        public double maxSwingRad(Constraint constraint) {
            return Math.min(2 * Math.PI, span * extentRad(constraint));
        }

        /**
         * A constraint's angular size seen from its centre: a cone's radius; for a polygon, the angle from the
         * centre to its farthest vertex (evojoint's choice: the paper's irregular datasets are not described).
         */
        public static double extentRad(Constraint constraint) {
            if (constraint instanceof ConeConstraint) {
                return ((ConeConstraint) constraint).radius();
            }
            double far = 0;
            for (Vec3 v : ((PolygonConstraint) constraint).vertices()) {
                far = Math.max(far, constraint.center().angleTo(v));
            }
            return far;
        }

        /** One swing of {@code a} by an angle uniform in {@code [0, maxSwingRad]}, uniform in azimuth. */
        public static void sample(Rng rng, Vec3 a, double maxSwingRad, double[] out) {
            double theta = maxSwingRad * rng.nextDouble();
            double phi = 2 * Math.PI * rng.nextDouble();
            Vec3 e1 = a.anyPerpendicular(), e2 = a.cross(e1);
            double c = Math.cos(phi), s = Math.sin(phi), h = Math.sin(theta / 2);
            out[0] = Math.cos(theta / 2);
            out[1] = h * (c * e1.x() + s * e2.x());
            out[2] = h * (c * e1.y() + s * e2.y());
            out[3] = h * (c * e1.z() + s * e2.z());
        }
    }
}
