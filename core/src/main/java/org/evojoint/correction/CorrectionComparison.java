package org.evojoint.correction;

import org.evojoint.constraint.Correction;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.Metrics;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * One orientation corrected by a network and exactly. The network's output is applied as {@link Metrics} applies
 * it (normalised, a zero output counting as the identity, the input mode honoured), so these numbers are what
 * {@code eval} would report for a one-pattern dataset. Immutable.
 *
 * @param input            the unit orientation {@code q}
 * @param target           what the network outputs
 * @param inputMode        what the network is fed for {@code q}
 * @param netInput         the reference input the output is applied to ({@link InputMode#netInput}): {@code q},
 *                         or its swing {@code s}; what the network was fed is {@link #fed}
 * @param output           the raw network output
 * @param netCorrection    the network's correction {@code k}: its unit output {@code o} (target
 *                         {@code correction}), or {@code o} times the inverse of the network's input (target
 *                         {@code corrected}), or {@code between(u, b^)} for the endpoint {@code u} and the
 *                         output's unit direction {@code b^} (target {@code endpoint}), after the net's dead zone
 *                         when it has one
 * @param netCorrected     the network-corrected orientation {@code k q} (for target {@code corrected} fed
 *                         {@code q} itself, {@code o}), negated when the net's targets are on the canonical
 *                         hemisphere and its {@code w} is negative
 * @param exact            the exact correction of {@code q}
 * @param angleDeg         the geodesic angle between the network-corrected and the exact corrected orientations
 * @param endpointDistance the distance between the limb endpoints under those two orientations (the Pythagorean
 *                         error; limb length 1)
 * @param turnDeg          the angle by which the network's correction turns
 * @param thresholdDeg     the turn above which the network counts as classifying the input invalid
 * @param networkInvalid   whether the network classifies the input invalid (turn above the threshold, compared in
 *                         radians exactly as {@link Metrics#evaluate} compares it)
 */
public record CorrectionComparison(Quaternion input, TargetKind target, InputMode inputMode, Quaternion netInput,
                                   Quaternion output, Quaternion netCorrection, Quaternion netCorrected,
                                   Correction exact, double angleDeg, double endpointDistance, double turnDeg,
                                   double thresholdDeg, boolean networkInvalid) {

    /** What the network was fed for {@link #netInput}: it, or in direction mode its limb direction about {@code limbAxis}. */
    public Quaternion fed(Vec3 limbAxis) {
        double[] r = netInput.toArray();
        inputMode.encode(r, 0, limbAxis, r, 0);
        return Quaternion.of(r, 0);
    }
}
