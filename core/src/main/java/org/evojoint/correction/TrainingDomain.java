package org.evojoint.correction;

import java.util.Locale;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Vec3;

/**
 * What a net was shown in training, from the configuration in its provenance, so that inputs outside it can be
 * counted and warned about: a network answers anything, but only what resembles its training patterns well.
 *
 * <p>A net in swing mode is always fed swings with {@code w >= 0}, the inputs of every sampler in that mode, so
 * nothing is outside. A net fed the orientation itself ({@code quaternion} mode) saw twists about the limb in the
 * sampler's range (none for {@code swing}, a range for {@code swing-twist}, any for {@code uniform}) and only
 * {@code w >= 0} unless the hemisphere was {@code both} or the sampler {@code uniform}. A file without a readable
 * configuration in its provenance says nothing about its training, and nothing is counted.
 *
 * @param known      whether the provenance told what the training inputs were
 * @param minTwistDeg the smallest twist about the limb seen in training, in degrees
 * @param maxTwistDeg the largest
 * @param negativeW  whether inputs with {@code w < 0} were seen
 * @param description the training inputs in words, for the warning
 */
public record TrainingDomain(boolean known, double minTwistDeg, double maxTwistDeg, boolean negativeW,
                             String description) {

    /** Twists within this many degrees of the range count as inside: rounding makes pure swings twist by 1e-14. */
    public static final double TWIST_TOLERANCE_DEG = 1e-6;

    private static final TrainingDomain ANYTHING = new TrainingDomain(false, -180, 180, true, "unknown");

    /** The domain of {@code net}'s training. */
    public static TrainingDomain of(NetFile net) {
        if (net.inputMode() != InputMode.QUATERNION) {
            return new TrainingDomain(true, -180, 180, true, net.inputMode() == InputMode.SWING
                    ? "any orientation, fed as its swing" : "any orientation, fed as its limb direction");
        }
        JsonNode config = net.provenance().get("config");
        if (config == null || !config.isObject()) {
            return ANYTHING;
        }
        DatasetSpec d;
        try {
            RunConfig rc = ConfigReader.fromJson(config);
            d = rc.dataset();
        } catch (IllegalArgumentException e) { // ConfigException included: a configuration of another version
            return ANYTHING;
        }
        boolean negative = d.hemisphere() == HemisphereMode.BOTH;
        if (d.sampler() instanceof SamplerSpec.Uniform) {
            return new TrainingDomain(true, -180, 180, d.hemisphere() != HemisphereMode.CANONICAL, "uniform rotations");
        }
        String w = negative ? "" : " with w >= 0";
        if (d.sampler() instanceof SamplerSpec.SwingTwist st) {
            return new TrainingDomain(true, st.minDeg(), st.maxDeg(), negative, String.format(Locale.ROOT,
                    "swings with twists in [%s, %s] deg%s", plain(st.minDeg()), plain(st.maxDeg()), w));
        }
        return new TrainingDomain(true, 0, 0, negative, "pure swings (no twist about the limb)" + w);
    }

    private static String plain(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }

    /** Counts of inputs outside a domain. Not thread-safe. */
    public static final class Counter {
        private final TrainingDomain domain;
        private final Vec3 axis;
        private long seen;
        private long twisted;
        private long negative;
        private long outside;

        Counter(TrainingDomain domain, Vec3 axis) {
            this.domain = domain;
            this.axis = axis;
        }

        /** Counts the unit orientation {@code (w, x, y, z)}. */
        public void add(double w, double x, double y, double z) {
            seen++;
            if (!domain.known) {
                return;
            }
            boolean t = false, n = false;
            if (domain.minTwistDeg > -180 || domain.maxTwistDeg < 180) {
                double p = x * axis.x() + y * axis.y() + z * axis.z();
                // the twist angle about a, with the twist on w >= 0: 2 atan2(p, w) for w >= 0
                double twist = Math.toDegrees(2 * Math.atan2(w < 0 ? -p : p, Math.abs(w)));
                t = twist < domain.minTwistDeg - TWIST_TOLERANCE_DEG || twist > domain.maxTwistDeg + TWIST_TOLERANCE_DEG;
            }
            if (!domain.negativeW) {
                n = w < 0;
            }
            twisted += t ? 1 : 0;
            negative += n ? 1 : 0;
            outside += t || n ? 1 : 0;
        }

        public long seen() {
            return seen;
        }

        /** Inputs whose twist about the limb is outside the trained range. */
        public long twisted() {
            return twisted;
        }

        /** Inputs with {@code w < 0} for a net trained on {@code w >= 0} only. */
        public long negativeW() {
            return negative;
        }

        /** Inputs outside the domain for either reason. */
        public long outside() {
            return outside;
        }

        /** One line for stderr, or null when every input was inside. */
        public String warning(String netName) {
            if (outside == 0) {
                return null;
            }
            return String.format(Locale.ROOT, "warning: %d of %d inputs lie outside what %s was trained on (%s, fed"
                    + " as given: io.inputMode %s): %d with twist about the limb, %d with w < 0; its"
                    + " corrections of them are unreliable (a net in %s mode handles any orientation)", outside,
                    seen, netName, domain.description, InputMode.QUATERNION.label(), twisted, negative,
                    InputMode.SWING.label());
        }
    }

    /** A counter of inputs outside this domain, for a net with limb axis {@code axis}. */
    public Counter counter(Vec3 axis) {
        return new Counter(this, axis);
    }
}
