package org.evojoint.quaternion;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ArbitrarySupplier;
import net.jqwik.api.Combinators;

/**
 * Shared jqwik arbitraries for quaternion and sphere properties. Components are drawn from jqwik's doubles
 * (with its edge cases: 0, +-1, ...), so axis-aligned and otherwise special inputs come up regularly. Use them
 * as {@code @ForAll(supplier = UnitQuaternions.class) Quaternion q}.
 */
public final class GeometryArbitraries {

    private GeometryArbitraries() {
    }

    private static Arbitrary<Double> component() {
        return Arbitraries.doubles().between(-1, 1).ofScale(12);
    }

    /** Unit quaternions: four components in [-1, 1], normalised (near-zero draws rejected). */
    public static Arbitrary<Quaternion> unitQuaternions() {
        return Combinators.combine(component(), component(), component(), component())
                .as(Quaternion::new)
                .filter(q -> q.norm() > 1e-3)
                .map(Quaternion::normalize);
    }

    /** Quaternions of any norm, components in [-2, 2]. */
    public static Arbitrary<Quaternion> quaternions() {
        Arbitrary<Double> c = Arbitraries.doubles().between(-2, 2).ofScale(12);
        return Combinators.combine(c, c, c, c).as(Quaternion::new);
    }

    /** Unit vectors: three components in [-1, 1], normalised (near-zero draws rejected). */
    public static Arbitrary<Vec3> unitVectors() {
        return Combinators.combine(component(), component(), component())
                .as(Vec3::new)
                .filter(v -> v.norm() > 1e-3)
                .map(Vec3::normalize);
    }

    public static final class UnitQuaternions implements ArbitrarySupplier<Quaternion> {
        @Override
        public Arbitrary<Quaternion> get() {
            return unitQuaternions();
        }
    }

    public static final class AnyQuaternions implements ArbitrarySupplier<Quaternion> {
        @Override
        public Arbitrary<Quaternion> get() {
            return quaternions();
        }
    }

    public static final class UnitVectors implements ArbitrarySupplier<Vec3> {
        @Override
        public Arbitrary<Vec3> get() {
            return unitVectors();
        }
    }
}
