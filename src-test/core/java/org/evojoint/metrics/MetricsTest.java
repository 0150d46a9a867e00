package org.evojoint.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Map;
import java.util.function.BiFunction;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Correction;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.Dataset;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Split;
import org.evojoint.dataset.TargetKind;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;

/** {@link Metrics#evaluate} on hand-made patterns whose errors are known in closed form. */
class MetricsTest {

    private static final Vec3 AXIS = Vec3.Y;
    private static final Joint JOINT = new Joint(Limb.along(AXIS), ConeConstraint.ofDegrees(AXIS, 20));
    private static final double EPS = 1e-12;

    /** Orientations whose endpoints lie 10, 5 and 19 degrees (valid) and 50, 120, 179 degrees (invalid) from Y. */
    private static final List<Quaternion> INPUTS = List.of(
            rot(Vec3.Z, 10), rot(new Vec3(1, 0, 1), 5).multiply(rot(Vec3.Y, 70)), rot(Vec3.X, -19),
            rot(Vec3.Z, 50), rot(new Vec3(1, 2, 3), 40).multiply(rot(Vec3.X, 120)).negate(), rot(Vec3.X, 179));

    private static Quaternion rot(Vec3 axis, double deg) {
        return Quaternion.fromAxisAngle(axis, Math.toRadians(deg));
    }

    private static PatternSet patterns(TargetKind kind) {
        double[][] in = new double[4][INPUTS.size()], out = new double[4][INPUTS.size()];
        boolean[] valid = new boolean[INPUTS.size()];
        for (int i = 0; i < INPUTS.size(); i++) {
            Quaternion q = INPUTS.get(i);
            Correction c = JOINT.correct(q);
            Quaternion t = kind == TargetKind.CORRECTION ? c.correction() : c.correction().multiply(q);
            if (kind == TargetKind.ENDPOINT) { // the nearest valid direction, as a pure quaternion
                Vec3 b = t.rotate(AXIS);
                t = new Quaternion(0, b.x(), b.y(), b.z());
            }
            for (int k = 0; k < 4; k++) {
                in[k][i] = q.toArray()[k];
                out[k][i] = t.toArray()[k];
            }
            valid[i] = c.valid();
        }
        return PatternSet.of(in, out, valid);
    }

    /** Component-major outputs, one quaternion per pattern from {@code f(pattern index, set)}. */
    private static double[][] outputs(PatternSet set, BiFunction<Integer, PatternSet, Quaternion> f) {
        double[][] o = new double[4][set.size()];
        for (int i = 0; i < set.size(); i++) {
            double[] q = f.apply(i, set).toArray();
            for (int k = 0; k < 4; k++) {
                o[k][i] = q[k];
            }
        }
        return o;
    }

    private static ErrorReport evaluate(PatternSet set, double[][] outputs, TargetKind kind) {
        return Metrics.evaluate(set, outputs, kind, AXIS, Metrics.DEFAULT_THRESHOLD_DEG);
    }

    @Test
    void fixtureHasThreeValidAndThreeInvalidPatternsAllClearOfTheThreshold() {
        PatternSet set = patterns(TargetKind.CORRECTION);

        assertThat(set.invalidCount()).isEqualTo(3);
        for (int i = 0; i < set.size(); i++) {
            assertThat(set.valid(i)).isEqualTo(i < 3);
            double turnDeg = Math.toDegrees(set.target(i).rotationAngle());
            if (set.valid(i)) {
                assertThat(turnDeg).isZero();
            } else {
                assertThat(turnDeg).isGreaterThan(10);
            }
        }
    }

    @ParameterizedTest
    @EnumSource(TargetKind.class)
    void perfectOutputsHaveNoErrorAndClassifyEverything(TargetKind kind) {
        PatternSet set = patterns(kind);

        ErrorReport r = evaluate(set, set.targets(), kind);

        assertThat(r.patterns()).isEqualTo(6);
        assertThat(r.sse()).isZero();
        assertThat(r.mse()).isZero();
        assertThat(r.meanPythagorean()).isCloseTo(0, within(EPS));
        assertThat(r.maxPythagorean()).isCloseTo(0, within(EPS));
        assertThat(r.meanAngularDeg()).isCloseTo(0, within(1e-9));
        assertThat(r.maxAngularDeg()).isCloseTo(0, within(1e-9));
        assertThat(r.thresholdDeg()).isEqualTo(1.0);
        assertThat(r.confusion()).isEqualTo(new Confusion(3, 0, 3, 0));
        assertThat(r.confusion().accuracy()).isEqualTo(1.0);
    }

    @ParameterizedTest
    @EnumSource(TargetKind.class)
    void constantOutputOffsetGivesTheSumOfSquaredOffsets(TargetKind kind) {
        PatternSet set = patterns(kind);
        Quaternion offset = new Quaternion(0.1, -0.2, 0.3, -0.4);

        ErrorReport r = evaluate(set, outputs(set, (i, s) -> s.target(i).plus(offset)), kind);

        assertThat(r.sse()).isCloseTo(6 * 0.30, within(EPS)); // 0.01 + 0.04 + 0.09 + 0.16 per pattern
        assertThat(r.mse()).isCloseTo(0.30 / 4, within(EPS));
        assertThat(Metrics.sse(outputs(set, (i, s) -> s.target(i).plus(offset)), set.targets(), 2))
                .isCloseTo(2 * 0.30, within(EPS));
    }

    /** The output turns the ideal orientation by {@code theta} about an axis perpendicular to the ideal endpoint. */
    @ParameterizedTest
    @ValueSource(doubles = {0.5, 5, 30, 90, 135, 170})
    void rotationErrorPerpendicularToTheLimbGivesChordAndAngle(double thetaDeg) {
        for (TargetKind kind : TargetKind.values()) {
            PatternSet set = patterns(kind);
            double[][] out = outputs(set, (i, s) -> {
                Quaternion ideal = kind == TargetKind.CORRECTION ? s.target(i).multiply(s.input(i)) : s.target(i);
                Vec3 b = kind == TargetKind.ENDPOINT ? direction(s.target(i)) : ideal.rotate(AXIS);
                Vec3 perp = rot(b, 37 * i).rotate(b.anyPerpendicular()); // some axis perpendicular to b
                if (kind == TargetKind.ENDPOINT) { // the direction turned by theta
                    Vec3 d = rot(perp, thetaDeg).rotate(b);
                    return new Quaternion(0, d.x(), d.y(), d.z());
                }
                // correction: the network's r k applied to q gives r (k q); corrected: r q' directly
                return rot(perp, thetaDeg).multiply(s.target(i));
            });

            ErrorReport r = evaluate(set, out, kind);

            double chord = 2 * Math.sin(Math.toRadians(thetaDeg) / 2);
            assertThat(r.meanPythagorean()).as("%s", kind).isCloseTo(chord, within(1e-12));
            assertThat(r.maxPythagorean()).as("%s", kind).isCloseTo(chord, within(1e-12));
            if (kind == TargetKind.ENDPOINT) {
                // both corrections are minimal swings from the same u, so the orientations differ by more than
                // theta (a twist too) unless the two directions lie on one great circle through u
                assertThat(r.meanAngularDeg()).as("%s", kind).isGreaterThanOrEqualTo(thetaDeg - 1e-9);
                assertThat(r.meanPythagoreanRaw()).as("%s", kind).isCloseTo(chord, within(1e-12));
            } else {
                assertThat(r.meanAngularDeg()).as("%s", kind).isCloseTo(thetaDeg, within(1e-9));
                assertThat(r.maxAngularDeg()).as("%s", kind).isCloseTo(thetaDeg, within(1e-9));
            }
            // for every target the 4-D distance is between orientations (or corrections) of unit length:
            // 2 sin(angle / 4) of the geodesic angle between them
            assertThat(r.maxDistance4d()).as("%s", kind)
                    .isCloseTo(2 * Math.sin(Math.toRadians(r.maxAngularDeg()) / 4), within(1e-9));
        }
    }

    /**
     * The 4-D distance means the same for every target: an endpoint net's direction {@code b^} and a correction
     * net's output {@code between(u, b^)}, the same correction, are equally far from the exact one.
     */
    @ParameterizedTest
    @ValueSource(doubles = {0, 3, 40, 150})
    void theFourDDistanceOfAnEndpointOutputIsThatOfTheSameCorrection(double offDeg) {
        PatternSet ends = patterns(TargetKind.ENDPOINT), corrections = patterns(TargetKind.CORRECTION);
        double[][] dirs = outputs(ends, (i, s) -> {
            Vec3 b = direction(s.target(i));
            Vec3 d = rot(rot(b, 11 * i).rotate(b.anyPerpendicular()), offDeg).rotate(b);
            return new Quaternion(0.2, 1.5 * d.x(), 1.5 * d.y(), 1.5 * d.z()); // w ignored, length 1.5
        });
        double[][] ks = outputs(corrections, (i, s) -> {
            Vec3 u = s.input(i).rotate(AXIS);
            Vec3 d = new Vec3(dirs[1][i], dirs[2][i], dirs[3][i]).normalize();
            return Quaternion.between(u, d).times(1.5);
        });

        ErrorReport e = evaluate(ends, dirs, TargetKind.ENDPOINT), c = evaluate(corrections, ks, TargetKind.CORRECTION);

        assertThat(e.meanDistance4d()).isCloseTo(c.meanDistance4d(), within(1e-12));
        assertThat(e.maxDistance4d()).isCloseTo(c.maxDistance4d(), within(1e-12));
        assertThat(e.meanDistance4dRaw()).isCloseTo(c.meanDistance4dRaw(), within(1e-12));
        assertThat(e.meanAngularDeg()).isCloseTo(c.meanAngularDeg(), within(1e-9));
        assertThat(e.meanPythagorean()).isCloseTo(c.meanPythagorean(), within(1e-12));
        if (offDeg == 0) {
            assertThat(e.maxDistance4d()).isCloseTo(0, within(1e-12));
            assertThat(e.meanDistance4dRaw()).isCloseTo(0.5, within(1e-12)); // |1.5 k - k|
        } else {
            assertThat(e.meanDistance4d()).isGreaterThan(2 * Math.sin(Math.toRadians(offDeg) / 4) - 1e-12);
        }
    }

    private static Vec3 direction(Quaternion pure) {
        return new Vec3(pure.x(), pure.y(), pure.z());
    }

    @Test
    void twistAboutTheIdealEndpointMovesNoEndpointButCountsAsAngle() {
        PatternSet set = patterns(TargetKind.CORRECTION);
        double[][] out = outputs(set, (i, s) -> {
            Vec3 b = s.target(i).multiply(s.input(i)).rotate(AXIS);
            return rot(b, 25).multiply(s.target(i));
        });

        ErrorReport r = evaluate(set, out, TargetKind.CORRECTION);

        assertThat(r.maxPythagorean()).isCloseTo(0, within(1e-12));
        assertThat(r.meanAngularDeg()).isCloseTo(25, within(1e-9));
    }

    @Test
    void meanAndMaxOverPatternsWithDifferentErrors() {
        PatternSet set = patterns(TargetKind.CORRECTED);
        double[] thetas = {0, 10, 20, 30, 40, 50};
        double[][] out = outputs(set, (i, s) -> {
            Vec3 b = s.target(i).rotate(AXIS);
            return rot(b.anyPerpendicular(), thetas[i]).multiply(s.target(i));
        });

        ErrorReport r = evaluate(set, out, TargetKind.CORRECTED);

        double meanChord = 0;
        for (double t : thetas) {
            meanChord += 2 * Math.sin(Math.toRadians(t) / 2) / thetas.length;
        }
        assertThat(r.meanAngularDeg()).isCloseTo(25, within(1e-9));
        assertThat(r.maxAngularDeg()).isCloseTo(50, within(1e-9));
        assertThat(r.meanPythagorean()).isCloseTo(meanChord, within(1e-12));
        assertThat(r.maxPythagorean()).isCloseTo(2 * Math.sin(Math.toRadians(25)), within(1e-12));
    }

    @Test
    void outputsAreNormalisedAndTheirSignIgnoredForGeometry() {
        PatternSet set = patterns(TargetKind.CORRECTION);
        ErrorReport exact = evaluate(set, set.targets(), TargetKind.CORRECTION);

        ErrorReport scaled = evaluate(set, outputs(set, (i, s) -> s.target(i).times(-2.5)), TargetKind.CORRECTION);

        assertThat(scaled.meanPythagorean()).isCloseTo(exact.meanPythagorean(), within(EPS));
        assertThat(scaled.meanAngularDeg()).isCloseTo(exact.meanAngularDeg(), within(1e-9));
        assertThat(scaled.confusion()).isEqualTo(exact.confusion());
        assertThat(scaled.sse()).isGreaterThan(6); // SSE compares the raw outputs
    }

    @Test
    void zeroAndNaNOutputsCountAsTheIdentity() {
        PatternSet set = patterns(TargetKind.CORRECTION);
        Quaternion nan = new Quaternion(Double.NaN, 0, 0, 0), zero = new Quaternion(0, 0, 0, 0);
        double meanAngle = 0, meanChord = 0;
        for (int i = 0; i < set.size(); i++) { // the uncorrected input's distance from the ideal
            double d = set.target(i).rotationAngle();
            meanAngle += Math.toDegrees(d) / set.size();
            meanChord += 2 * Math.sin(d / 2) / set.size(); // the correction swings the endpoint by d
        }

        for (Quaternion o : new Quaternion[] {zero, nan, Quaternion.IDENTITY,
                new Quaternion(Double.POSITIVE_INFINITY, 0, 0, 0)}) {
            ErrorReport r = evaluate(set, outputs(set, (i, s) -> o), TargetKind.CORRECTION);

            assertThat(r.meanAngularDeg()).as("%s", o).isCloseTo(meanAngle, within(1e-9));
            assertThat(r.meanPythagorean()).as("%s", o).isCloseTo(meanChord, within(1e-12));
            assertThat(r.confusion()).as("%s", o).isEqualTo(new Confusion(0, 0, 3, 3));
        }
        assertThat(evaluate(set, outputs(set, (i, s) -> zero), TargetKind.CORRECTION).sse()).isCloseTo(6, within(EPS));
    }

    @Test
    void aZeroOrNaNEndpointDirectionIsTheIdentityCorrection() {
        PatternSet set = patterns(TargetKind.ENDPOINT);
        double meanChord = 0;
        for (int i = 0; i < set.size(); i++) { // the uncorrected endpoint's distance from the nearest valid one
            meanChord += set.input(i).rotate(AXIS).distanceTo(direction(set.target(i))) / set.size();
        }
        // a w output alone is no direction
        for (Quaternion o : new Quaternion[] {new Quaternion(0, 0, 0, 0), new Quaternion(0.7, 0, 0, 0),
                new Quaternion(0, Double.NaN, 0, 0), new Quaternion(0, 0, Double.POSITIVE_INFINITY, 0)}) {
            ErrorReport r = evaluate(set, outputs(set, (i, s) -> o), TargetKind.ENDPOINT);

            assertThat(r.meanPythagorean()).as("%s", o).isCloseTo(meanChord, within(1e-12));
            assertThat(r.meanAngularDeg()).as("%s", o).isPositive();
            assertThat(r.confusion()).as("%s", o).isEqualTo(new Confusion(0, 0, 3, 3));
        }
        double[] k = new double[4], zero = {0.7, 0, 0, 0};
        Quaternion q = INPUTS.get(3);
        Metrics.unitOutput(zero, q.w(), q.x(), q.y(), q.z(), AXIS, TargetKind.ENDPOINT);
        Metrics.networkCorrected(zero, q.w(), q.x(), q.y(), q.z(), AXIS, TargetKind.ENDPOINT, k);
        assertThat(k).containsExactly(q.toArray()); // the identity correction, exactly
    }

    @Test
    void anEndpointOutputsLengthShowsOnlyInTheRawMeasuresAndItsWOnlyInSse() {
        PatternSet set = patterns(TargetKind.ENDPOINT);
        ErrorReport exact = evaluate(set, set.targets(), TargetKind.ENDPOINT);
        // (0.3, 2 b): the direction is b, the raw endpoint 2 b is 1 off, the raw output sqrt(0.09 + 1) off (0, b)
        ErrorReport scaled = evaluate(set, outputs(set, (i, s) -> s.target(i).times(2).plus(
                new Quaternion(0.3, 0, 0, 0))), TargetKind.ENDPOINT);

        assertThat(scaled.meanPythagorean()).isCloseTo(exact.meanPythagorean(), within(EPS));
        assertThat(scaled.meanDistance4d()).isCloseTo(0, within(EPS));
        assertThat(scaled.meanPythagoreanRaw()).isCloseTo(1, within(EPS));
        assertThat(scaled.meanDistance4dRaw()).isCloseTo(1, within(EPS)); // the exact correction at length 2
        assertThat(scaled.sse()).isCloseTo(6 * 1.09, within(EPS));
        assertThat(scaled.confusion()).isEqualTo(exact.confusion());
    }

    @Test
    void zeroOutputForCorrectedTargetIsTheIdentityOrientation() {
        PatternSet set = patterns(TargetKind.CORRECTED);

        ErrorReport r = evaluate(set, new double[4][set.size()], TargetKind.CORRECTED);

        double meanAngle = 0;
        for (int i = 0; i < set.size(); i++) {
            meanAngle += Math.toDegrees(set.target(i).rotationAngle()) / set.size();
        }
        assertThat(r.meanAngularDeg()).isCloseTo(meanAngle, within(1e-9));
    }

    /** Turns by pattern: valid 0, 2, 0.5 degrees; invalid the exact correction, 0, 1.5 degrees. */
    private static double[][] classifierOutputs(PatternSet set, TargetKind kind) {
        List<Quaternion> turns = List.of(Quaternion.IDENTITY, rot(Vec3.X, 2), rot(Vec3.Z, -0.5),
                JOINT.correct(set.input(3)).correction(), Quaternion.IDENTITY, rot(new Vec3(1, 1, 0), 1.5).negate());
        // with target "corrected" the network outputs the orientation itself: the turn applied to the input; with
        // "endpoint" the limb direction turned by as much (about an axis perpendicular to it)
        return outputs(set, (i, s) -> {
            if (kind == TargetKind.ENDPOINT) {
                Vec3 u = s.input(i).rotate(AXIS);
                Vec3 d = Quaternion.fromAxisAngle(u.anyPerpendicular(), turns.get(i).rotationAngle()).rotate(u);
                return new Quaternion(0, d.x(), d.y(), d.z());
            }
            return kind == TargetKind.CORRECTION ? turns.get(i) : turns.get(i).multiply(s.input(i));
        });
    }

    @ParameterizedTest
    @EnumSource(TargetKind.class)
    void thresholdDecidesTheConfusionCounts(TargetKind kind) {
        PatternSet set = patterns(kind);
        double[][] out = classifierOutputs(set, kind);

        Confusion at1 = Metrics.evaluate(set, out, kind, AXIS, 1.0).confusion();
        Confusion at3 = Metrics.evaluate(set, out, kind, AXIS, 3.0).confusion();
        Confusion at0 = Metrics.evaluate(set, out, kind, AXIS, 0.25).confusion();

        assertThat(at1).isEqualTo(new Confusion(2, 1, 2, 1));
        assertThat(at1.accuracy()).isCloseTo(4 / 6.0, within(EPS));
        assertThat(at3).isEqualTo(new Confusion(1, 0, 3, 2));
        assertThat(at0).isEqualTo(new Confusion(2, 2, 1, 1));
        assertThat(Metrics.evaluate(set, out, kind, AXIS, 3.0).thresholdDeg()).isEqualTo(3.0);
    }

    @Test
    void emptySetHasNoMeans() {
        ErrorReport r = evaluate(PatternSet.empty(), new double[4][0], TargetKind.CORRECTION);

        assertThat(r.patterns()).isZero();
        assertThat(r.sse()).isZero();
        assertThat(r.mse()).isNaN();
        assertThat(r.meanAngularDeg()).isNaN();
        assertThat(r.confusion().total()).isZero();
        assertThat(r.confusion().accuracy()).isNaN();
    }

    @ParameterizedTest
    @EnumSource(InputMode.class)
    void everyNonEmptySplitIsEvaluatedAsAlone(InputMode mode) {
        Topology t = Topology.layered(4, 3, 4, Activation.LOGISTIC, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = Math.sin(1 + i); // any fixed weights: the outputs need not be good, only the same
        }
        Network net = Network.of(t, p);
        PatternSet train = patterns(TargetKind.CORRECTION), test = PatternSet.concat(train, train);
        Dataset data = new Dataset(Map.of(Split.TRAIN, train, Split.TEST, test), Map.of());

        Map<Split, ErrorReport> m = Metrics.evaluateSplits(net, data, TargetKind.CORRECTION, mode, AXIS, 1.0);

        assertThat(m.keySet()).containsExactly(Split.TRAIN, Split.TEST);
        assertThat(m.get(Split.TRAIN)).isEqualTo(Metrics.evaluate(net, train, TargetKind.CORRECTION, mode, AXIS, 1.0));
        assertThat(m.get(Split.TEST)).isEqualTo(Metrics.evaluate(net, test, TargetKind.CORRECTION, mode, AXIS, 1.0));
        assertThat(m.get(Split.TEST).patterns()).isEqualTo(12);
    }
}
