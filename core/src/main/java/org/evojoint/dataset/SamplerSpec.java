package org.evojoint.dataset;

import java.util.List;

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
        SWING("swing"), SWING_TWIST("swing-twist"), UNIFORM("uniform");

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
}
