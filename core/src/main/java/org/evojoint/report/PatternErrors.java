package org.evojoint.report;

import org.evojoint.dataset.PatternSet;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Vec3;

/**
 * A network's error on each pattern of a set against the pattern's position (Fig. 5): the angle between the limb's
 * direction under the input orientation, {@code q a q*}, and the constraint's centre, beside the pattern's 4-D
 * distance and endpoint error. Computed by the project's evaluator ({@link Metrics#evaluate}, what {@code eval}
 * runs): the network is fed as its file says, its outputs for the whole set are computed at once, and each
 * pattern's figures are the evaluator's on that pattern alone, so that their means are bit for bit the set's.
 * Immutable.
 *
 * @param angleDeg    per pattern, the angle in degrees between the limb's direction and the constraint's centre
 * @param distance4d  per pattern, the 4-D distance between the (normalised) output and the target
 * @param endpoint    per pattern, the endpoint ("Pythagorean") error of the normalised output
 * @param valid       per pattern, whether its input is valid
 * @param overall     the evaluator's figures on the whole set
 */
public record PatternErrors(double[] angleDeg, double[] distance4d, double[] endpoint, boolean[] valid,
                            ErrorReport overall) {

    public PatternErrors {
        angleDeg = angleDeg.clone();
        distance4d = distance4d.clone();
        endpoint = endpoint.clone();
        valid = valid.clone();
    }

    @Override
    public double[] angleDeg() {
        return angleDeg.clone();
    }

    @Override
    public double[] distance4d() {
        return distance4d.clone();
    }

    @Override
    public double[] endpoint() {
        return endpoint.clone();
    }

    @Override
    public boolean[] valid() {
        return valid.clone();
    }

    public int size() {
        return valid.length;
    }

    /** The errors of {@code net} on {@code set}, positions measured from the constraint centre {@code center}. */
    public static PatternErrors of(NetFile net, PatternSet set, Vec3 center) {
        int n = set.size();
        double[][] out = net.outputs(set);
        // applied as the file says, dead zone included, as evojoint eval applies it
        ErrorReport all = Metrics.evaluate(set, out, net.target(), net.targetHemisphere(), net.inputMode(),
                net.limbAxis(), Metrics.DEFAULT_THRESHOLD_DEG, net.deadZone());
        double[] angle = new double[n], d4 = new double[n], py = new double[n];
        boolean[] valid = new boolean[n];
        double[][] in = set.inputs(), tg = set.targets();
        Vec3 c = center.normalize(), a = net.limbAxis();
        for (int i = 0; i < n; i++) {
            double[][] pin = new double[4][1], ptg = new double[4][1], pout = new double[4][1];
            for (int k = 0; k < 4; k++) {
                pin[k][0] = in[k][i];
                ptg[k][0] = tg[k][i];
                pout[k][0] = out[k][i];
            }
            PatternSet one = PatternSet.of(pin, ptg, new boolean[] {set.valid(i)});
            ErrorReport r = Metrics.evaluate(one, pout, net.target(), net.targetHemisphere(), net.inputMode(), a,
                    Metrics.DEFAULT_THRESHOLD_DEG, net.deadZone());
            d4[i] = r.meanDistance4d();
            py[i] = r.meanPythagorean();
            valid[i] = set.valid(i);
            angle[i] = Math.toDegrees(set.input(i).rotate(a).angleTo(c));
        }
        return new PatternErrors(angle, d4, py, valid, all);
    }
}
