package org.evojoint.family;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.PolygonConstraint;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;

/**
 * The family generator's promises over many seeds and specs, each checked by a computation of its own rather than
 * the generator's: simplicity by pairwise arc intersection, the boundary's distance range by dense sampling of the
 * edges, convexity by the side of every edge's great circle the other vertices lie on.
 */
class FamilyProperties {

    @Provide
    Arbitrary<FamilySpec> specs() {
        Arbitrary<Long> seed = Arbitraries.longs();
        Arbitrary<Integer> minV = Arbitraries.integers().between(3, 8);
        Arbitrary<Integer> spanV = Arbitraries.integers().between(0, 8);
        Arbitrary<Double> lo = Arbitraries.doubles().between(15, 60);
        Arbitrary<Double> span = Arbitraries.doubles().between(30, 70);
        Arbitrary<Double> convex = Arbitraries.of(0.0, 0.3, 0.5, 1.0);
        return Combinators.combine(seed, minV, spanV, lo, span, convex).as((s, v, dv, l, w, cs) ->
                // concave polygons of 4 vertices within a narrow range are rare draws: from 5 on they are common
                new FamilySpec(s, 6, cs < 1 ? Math.max(5, v) : v, Math.max(5, v) + dv, l, Math.min(l + w, 120), cs,
                        10, 3, 10, 150, List.of(FamilySpec.Alignment.values()), 0.5, 0.25, 0.75));
    }

    @Provide
    Arbitrary<FamilySpec> defaults() {
        return Arbitraries.longs().map(FamilySpec.DEFAULT::withSeed);
    }

    @Property(tries = 25)
    void theDefaultFamilyHoldsItsRangesAndShares(@ForAll("defaults") FamilySpec spec) {
        Family f = FamilyGenerator.generate(spec);
        assertThat(f.joints()).hasSize(25);
        assertThat(f.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONVEX)).hasSize(10);
        assertThat(f.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONCAVE)).hasSize(10);
        assertThat(f.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONE)).hasSize(5);
        for (FamilySpec.Alignment a : FamilySpec.Alignment.values()) {
            assertThat(f.joints().subList(0, 20).stream().filter(j -> j.alignment() == a)).as("%s", a).hasSize(5);
        }
        assertThat(f.joints().subList(0, 20).stream().filter(j -> j.centerOffsetDeg() > 0)).hasSize(10);
        assertThat(f.joints().subList(20, 25).stream().filter(j -> j.centerOffsetDeg() > 0)).hasSize(3);
        f.joints().forEach(j -> check(spec, j));
    }

    @Property(tries = 60)
    void everyJointOfAnySpecHoldsItsRanges(@ForAll("specs") FamilySpec spec) {
        Family f = FamilyGenerator.generate(spec);
        assertThat(f.joints()).hasSize(spec.size());
        long convex = f.joints().stream().filter(j -> j.shape() == FamilyJoint.Shape.CONVEX).count();
        assertThat(convex).isEqualTo(Math.round(spec.convexShare() * spec.polygons()));
        assertThat(f.joints().stream().map(FamilyJoint::name).distinct()).hasSize(spec.size());
        f.joints().forEach(j -> check(spec, j));
    }

    @Property(tries = 10)
    void theSameSpecAndSeedGiveTheSameFamily(@ForAll("defaults") FamilySpec spec) {
        assertThat(FamilyGenerator.generate(spec).toJson()).isEqualTo(FamilyGenerator.generate(spec).toJson());
        assertThat(FamilyGenerator.generate(spec.withSeed(spec.seed() + 1)).toJson())
                .isNotEqualTo(FamilyGenerator.generate(spec).toJson());
    }

    private static void check(FamilySpec spec, FamilyJoint j) {
        Vec3 a = j.limbAxis();
        Vec3 c = j.constraint().center().normalize();
        // the parts are what a configuration file holds, and read back to the same joint
        ObjectNode tree = JsonNodeFactory.instance.objectNode();
        tree.set("limb", j.limbJson());
        tree.set("constraint", j.constraintJson());
        RunConfig read = ConfigReader.fromJson(tree);
        assertThat(read.limbAxis().angleTo(a)).isLessThan(1e-12);
        assertThat(read.constraint().shape()).isEqualTo(j.constraint().shape());
        // alignment
        switch (j.alignment()) {
            case X -> assertThat(a).isEqualTo(Vec3.X);
            case Y -> assertThat(a).isEqualTo(Vec3.Y);
            case Z -> assertThat(a).isEqualTo(Vec3.Z);
            default -> {
                for (Vec3 axis : List.of(Vec3.X, Vec3.Y, Vec3.Z)) {
                    double angle = Math.toDegrees(Math.min(a.angleTo(axis), a.angleTo(axis.negate())));
                    assertThat(angle).isGreaterThanOrEqualTo(FamilyGenerator.OBLIQUE_MARGIN_DEG - 1e-9);
                }
            }
        }
        // the rest pose is valid, and the centre is off the limb by the documented fraction of its distance
        assertThat(j.joint().isValid(Quaternion.IDENTITY)).isTrue();
        double offset = Math.toDegrees(a.angleTo(c));
        assertThat(offset).isCloseTo(j.centerOffsetDeg(), within(1e-9));
        if (offset > 1e-9) {
            assertThat(offset).isBetween(spec.minOffCenter() * j.nearestDeg() - 1e-6,
                    spec.maxOffCenter() * j.nearestDeg() + 1e-6);
        }
        assertThat(j.restMarginDeg()).isGreaterThanOrEqualTo((1 - spec.maxOffCenter()) * j.nearestDeg() - 1e-6);
        assertThat(j.name()).contains("-" + j.alignment().label())
                .endsWith(offset > 0 ? "-off" : j.alignment().label());
        if (j.constraint() instanceof ConstraintConfig.Cone cone) {
            assertThat(cone.radiusDeg()).isBetween(spec.minConeDeg(), spec.maxConeDeg());
            assertThat(j.name()).contains("-cone-" + FamilyGenerator.number(cone.radiusDeg()) + "-");
            return;
        }
        List<Vec3> v = ((ConstraintConfig.Polygon) j.constraint()).vertices().stream().map(Vec3::normalize).toList();
        int n = v.size();
        assertThat(n).isBetween(spec.minVertices(), spec.maxVertices());
        assertThat(j.name()).contains("-" + n + "v-").contains(j.shape().label());
        PolygonConstraint.of(c, v); // accepted
        assertSimple(v);
        // the whole boundary, edges sampled densely, lies in the range; the measured extremes agree
        double min = 180, max = 0;
        for (int i = 0; i < n; i++) {
            Vec3 p = v.get(i), q = v.get((i + 1) % n);
            double len = p.angleTo(q);
            assertThat(Math.toDegrees(len)).as("edge %d of %s", i, j.name()).isGreaterThan(1); // not degenerate
            Vec3 t = q.minus(p.times(p.dot(q))).normalize();
            for (int s = 0; s <= 400; s++) {
                double x = len * s / 400;
                Vec3 b = p.times(Math.cos(x)).plus(t.times(Math.sin(x)));
                double d = Math.toDegrees(b.angleTo(c));
                min = Math.min(min, d);
                max = Math.max(max, d);
            }
        }
        double hi = j.shape() == FamilyJoint.Shape.CONVEX
                ? Math.min(spec.maxBoundaryDeg(), FamilySpec.CONVEX_LIMIT_DEG) : spec.maxBoundaryDeg();
        assertThat(min).isGreaterThanOrEqualTo(spec.minBoundaryDeg() - 1e-7).isCloseTo(j.nearestDeg(), within(0.01));
        assertThat(max).isLessThanOrEqualTo(hi + 1e-7).isCloseTo(j.farthestDeg(), within(0.01));
        // convex: every edge's great circle has all other vertices on the centre's side; concave: some has not
        boolean separated = false;
        for (int i = 0; i < n; i++) {
            Vec3 normal = v.get(i).cross(v.get((i + 1) % n));
            double side = Math.signum(normal.dot(c));
            for (int k = 0; k < n; k++) {
                if (k != i && k != (i + 1) % n && normal.dot(v.get(k)) * side < 0) {
                    separated = true;
                }
            }
        }
        assertThat(separated).as("%s is concave", j.name()).isEqualTo(j.shape() == FamilyJoint.Shape.CONCAVE);
        assertThat(j.reflexVertices() > 0).isEqualTo(j.shape() == FamilyJoint.Shape.CONCAVE);
    }

    /** No two non-neighbouring edges meet, by intersecting their great circles; neighbours share only a vertex. */
    private static void assertSimple(List<Vec3> v) {
        int n = v.size();
        for (int i = 0; i < n; i++) {
            for (int k = i + 1; k < n; k++) {
                Vec3 a = v.get(i), b = v.get((i + 1) % n), p = v.get(k), q = v.get((k + 1) % n);
                if ((i + 1) % n == k || (k + 1) % n == i) {
                    Vec3 shared = (i + 1) % n == k ? b : a;
                    Vec3 other = shared == b ? a : b;
                    Vec3 next = shared == b ? q : p;
                    // folding back: the other edge's far end on this edge's great circle, on the same side
                    double fold = a.cross(b).normalize().dot(next);
                    assertThat(Math.abs(fold) > 1e-9 || other.minus(shared).dot(next.minus(shared)) < 0)
                            .as("edges %d and %d fold back", i, k).isTrue();
                    continue;
                }
                Vec3 x = a.cross(b).cross(p.cross(q)).normalize();
                for (Vec3 m : List.of(x, x.negate())) {
                    boolean onFirst = a.cross(m).dot(a.cross(b)) >= 0 && m.cross(b).dot(a.cross(b)) >= 0;
                    boolean onSecond = p.cross(m).dot(p.cross(q)) >= 0 && m.cross(q).dot(p.cross(q)) >= 0;
                    assertThat(onFirst && onSecond).as("edges %d and %d cross", i, k).isFalse();
                }
            }
        }
    }
}
