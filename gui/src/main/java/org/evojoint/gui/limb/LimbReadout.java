package org.evojoint.gui.limb;

import java.util.Locale;
import java.util.Objects;

import org.evojoint.constraint.Correction;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * One posed orientation of the limb corrected exactly and, when there is a net, by the network: what the view
 * shows live while the limb is dragged. Immutable.
 *
 * @param orientation the posed unit orientation
 * @param endpoint    its limb endpoint
 * @param exact       the core's exact correction of it
 * @param comparison  the network's correction compared with the exact one, or null without a net
 */
public record LimbReadout(Quaternion orientation, Vec3 endpoint, Correction exact, CorrectionComparison comparison) {

    public LimbReadout {
        Objects.requireNonNull(orientation, "orientation");
        Objects.requireNonNull(endpoint, "endpoint");
        Objects.requireNonNull(exact, "exact");
    }

    /** Whether a network corrected it too. */
    public boolean hasNet() {
        return comparison != null;
    }

    /** The limb endpoint after the exact correction. */
    public Vec3 exactEndpoint(Vec3 axis) {
        return exact.corrected().rotate(axis);
    }

    /** The limb endpoint after the network's correction; only with a net. */
    public Vec3 networkEndpoint(Vec3 axis) {
        return comparison.netCorrected().rotate(axis);
    }

    /** The verdict in words: valid or not by the exact constraint, and how the network classifies it. */
    public String verdict() {
        String exactWord = exact.valid() ? "valid" : String.format(Locale.ROOT, "invalid (%.2f deg outside)",
                Math.toDegrees(exact.distance()));
        if (comparison == null) {
            return "exact: " + exactWord;
        }
        return String.format(Locale.ROOT, "exact: %s; network: %s (turns %.2f deg, threshold %s deg)", exactWord,
                comparison.networkInvalid() ? "invalid" : "valid", comparison.turnDeg(),
                plain(comparison.thresholdDeg()));
    }

    /** The network's error in words: the angle between the two corrected orientations and the endpoint distance. */
    public String difference() {
        if (comparison == null) {
            return "no network: open or select a net to compare";
        }
        return String.format(Locale.ROOT, "network vs exact: %.3f deg apart, endpoints %.4f apart",
                comparison.angleDeg(), comparison.endpointDistance());
    }

    private static String plain(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }
}
