package org.evojoint.gui.limb;

import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.stream.IntStream;

import org.evojoint.constraint.Joint;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.correction.NetworkCorrector;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.PatternSet;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * What the 3D limb view draws, computed once per net and dataset (off the UI thread): the joint and its boundary,
 * the limb endpoints of the test patterns with the exactly and the network-corrected endpoints and the network's
 * error on each, and the endpoints of the training and validation patterns. Every number comes from the core:
 * the network's corrections and errors are {@link NetworkCorrector}'s batch comparisons
 * ({@link CorrectionComparison#endpointDistance()}, the Pythagorean error of docs/datasets.md), the exact ones the
 * joint's. Immutable.
 */
public final class LimbScene {

    private final Joint joint;
    private final String label;
    private final List<Vec3> boundary;
    private final double[] test, ideal, network, errors, training, validation;
    private final boolean[] valid;
    private final boolean hasNet;
    private final double minError, maxError;
    private final ErrorReport testReport; // null: no net or no test patterns

    private LimbScene(Joint joint, String label, boolean hasNet, double[] test, double[] ideal, double[] network,
                      double[] errors, boolean[] valid, double[] training, double[] validation,
                      ErrorReport testReport) {
        this.testReport = testReport;
        this.joint = joint;
        this.label = label;
        this.boundary = List.copyOf(SphereGeometry.boundary(joint.constraint()));
        this.hasNet = hasNet;
        this.test = test;
        this.ideal = ideal;
        this.network = network;
        this.errors = errors;
        this.valid = valid;
        this.training = training;
        this.validation = validation;
        this.minError = hasNet && errors.length > 0 ? Arrays.stream(errors).min().orElseThrow() : 0;
        this.maxError = hasNet && errors.length > 0 ? Arrays.stream(errors).max().orElseThrow() : 0;
    }

    /**
     * The scene of {@code net} (may be null) against {@code dataset} (may be null), one of them given: the net's
     * joint when there is a net, otherwise the dataset's. Without a dataset there are no patterns; without a net
     * the test patterns have no error and no network correction.
     */
    public static LimbScene of(NetFile net, Dataset dataset, Joint datasetJoint, String label) {
        Objects.requireNonNull(label, "label");
        if (net == null && (dataset == null || datasetJoint == null)) {
            throw new IllegalArgumentException("a limb scene needs a net or a dataset with its joint");
        }
        NetworkCorrector corrector = net == null ? null : new NetworkCorrector(net);
        Joint joint = net != null ? corrector.joint() : datasetJoint;
        Vec3 axis = joint.limb().restDirection();
        if (dataset == null) {
            return new LimbScene(joint, label, net != null, new double[0], new double[0], new double[0],
                    new double[0], new boolean[0], new double[0], new double[0], null);
        }
        PatternSet t = dataset.test();
        int n = t.size();
        double[] test = endpoints(t, axis), ideal = new double[3 * n], network = new double[net != null ? 3 * n : 0];
        double[] errors = new double[net != null ? n : 0];
        boolean[] valid = new boolean[n];
        if (corrector != null && n > 0) {
            CorrectionComparison[] out = new CorrectionComparison[n];
            corrector.compare(unit(t), n, out);
            for (int i = 0; i < n; i++) {
                CorrectionComparison c = out[i];
                put(ideal, i, c.exact().corrected().rotate(axis));
                put(network, i, c.netCorrected().rotate(axis));
                errors[i] = c.endpointDistance();
                valid[i] = c.exact().valid();
            }
        } else {
            for (int i = 0; i < n; i++) {
                var c = joint.correct(t.input(i).normalize());
                put(ideal, i, c.corrected().rotate(axis));
                valid[i] = c.valid();
            }
        }
        // the test split's metrics exactly as evojoint eval computes and prints them, the net's dead zone applied
        ErrorReport report = net != null && n > 0 ? testReport(net, t) : null;
        return new LimbScene(joint, label, net != null, test, ideal, network, errors, valid,
                endpoints(dataset.train(), axis), endpoints(dataset.validation(), axis), report);
    }

    /** {@code net}'s metrics on {@code t} as {@code evojoint eval} computes them (EvalCommand), zone included. */
    private static ErrorReport testReport(NetFile net, PatternSet t) {
        return Metrics.evaluate(t, net.outputs(t), net.target(), net.targetHemisphere(),
                net.inputMode(), net.limbAxis(), Metrics.DEFAULT_THRESHOLD_DEG, net.deadZone());
    }

    /** The patterns' orientations normalised as the CLI's correction normalises them, component-major. */
    private static double[][] unit(PatternSet s) {
        double[][] q = new double[4][s.size()];
        for (int i = 0; i < s.size(); i++) {
            Quaternion u = s.input(i).normalize();
            q[0][i] = u.w();
            q[1][i] = u.x();
            q[2][i] = u.y();
            q[3][i] = u.z();
        }
        return q;
    }

    private static double[] endpoints(PatternSet s, Vec3 axis) {
        double[] out = new double[3 * s.size()];
        for (int i = 0; i < s.size(); i++) {
            put(out, i, s.input(i).normalize().rotate(axis));
        }
        return out;
    }

    private static void put(double[] a, int i, Vec3 v) {
        a[3 * i] = v.x();
        a[3 * i + 1] = v.y();
        a[3 * i + 2] = v.z();
    }

    private static Vec3 get(double[] a, int i) {
        return new Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
    }

    /** The net's metrics on the test split, as {@code evojoint eval} reports them; empty without a net or patterns. */
    public Optional<ErrorReport> testReport() {
        return Optional.ofNullable(testReport);
    }

    /** {@link #testReport()} in one line, or "" when there is none. */
    public String testSummary() {
        if (testReport == null) {
            return "";
        }
        ErrorReport r = testReport;
        return String.format(Locale.ROOT, "test split (%d patterns): mean endpoint error %.4f (max %.4f), "
                + "MSE %.3g, mean angle %.2f deg; validity accuracy %.1f %% at %.2g deg, as evojoint eval reports",
                r.patterns(), r.meanPythagorean(), r.maxPythagorean(), r.mse(), r.meanAngularDeg(),
                100 * r.confusion().accuracy(), r.thresholdDeg());
    }

    public Joint joint() {
        return joint;
    }

    /** Where it comes from, for titles. */
    public String label() {
        return label;
    }

    /** The constraint's boundary as a closed polyline on the unit sphere. */
    public List<Vec3> boundary() {
        return boundary;
    }

    /** Whether a network corrected the patterns (errors and network corrections exist). */
    public boolean hasNet() {
        return hasNet;
    }

    public int testCount() {
        return valid.length;
    }

    /** Test pattern {@code i}'s limb endpoint. */
    public Vec3 testEndpoint(int i) {
        return get(test, i);
    }

    /** Its limb endpoint after the exact correction (the endpoint itself when the pattern is valid). */
    public Vec3 idealEndpoint(int i) {
        return get(ideal, i);
    }

    /** Its limb endpoint after the network's correction; only with a net. */
    public Vec3 networkEndpoint(int i) {
        requireNet();
        return get(network, i);
    }

    /** The network's error on it: the distance between the exactly and the network-corrected endpoints. */
    public double error(int i) {
        requireNet();
        return errors[i];
    }

    public boolean valid(int i) {
        return valid[i];
    }

    public double minError() {
        return minError;
    }

    public double maxError() {
        return maxError;
    }

    /** The test endpoints as {@code x, y, z} per pattern; a copy. */
    public double[] testEndpoints() {
        return test.clone();
    }

    /** The training patterns' endpoints as {@code x, y, z} per pattern; a copy. */
    public double[] trainingEndpoints() {
        return training.clone();
    }

    /** The validation patterns' endpoints as {@code x, y, z} per pattern; a copy. */
    public double[] validationEndpoints() {
        return validation.clone();
    }

    /**
     * The test patterns ordered by decreasing network error; without a net, by decreasing exact correction (the
     * farthest outside the constraint first), the worst a net could do on them.
     */
    public int[] byDecreasingError() {
        double[] key = new double[testCount()];
        for (int i = 0; i < key.length; i++) {
            key[i] = hasNet ? errors[i] : testEndpoint(i).angleTo(idealEndpoint(i));
        }
        return IntStream.range(0, key.length).boxed().sorted((a, b) -> Double.compare(key[b], key[a]))
                .mapToInt(Integer::intValue).toArray();
    }

    private void requireNet() {
        if (!hasNet) {
            throw new IllegalStateException("no network corrected these patterns");
        }
    }
}
