package org.evojoint.quaternion;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.evojoint.quaternion.GeometryAssertions.assertClose;

import net.jqwik.api.Assume;
import net.jqwik.api.Example;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.evojoint.quaternion.GeometryArbitraries.AnyQuaternions;

/** The Hamilton product on quaternions of any norm (components in [-2, 2]). */
class QuaternionAlgebraProperties {

    private static final double EPS = 1e-12;

    @Example
    void basisFollowsHamiltonsRules() {
        Quaternion i = Quaternion.of(0, 1, 0, 0), j = Quaternion.of(0, 0, 1, 0), k = Quaternion.of(0, 0, 0, 1);
        Quaternion minusOne = Quaternion.of(-1, 0, 0, 0);
        assertClose(i.multiply(j), k, 0);
        assertClose(j.multiply(k), i, 0);
        assertClose(k.multiply(i), j, 0);
        assertClose(j.multiply(i), k.negate(), 0);
        assertClose(i.multiply(i), minusOne, 0);
        assertClose(i.multiply(j).multiply(k), minusOne, 0);
    }

    @Property(tries = 500)
    void productIsAssociative(@ForAll(supplier = AnyQuaternions.class) Quaternion a,
                              @ForAll(supplier = AnyQuaternions.class) Quaternion b,
                              @ForAll(supplier = AnyQuaternions.class) Quaternion c) {
        assertClose(a.multiply(b).multiply(c), a.multiply(b.multiply(c)), EPS * 64);
    }

    @Property(tries = 300)
    void identityIsNeutralOnBothSides(@ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        assertClose(Quaternion.IDENTITY.multiply(q), q, 0);
        assertClose(q.multiply(Quaternion.IDENTITY), q, 0);
    }

    @Property(tries = 500)
    void productWithConjugateIsSquaredNorm(@ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        double n2 = q.norm() * q.norm();
        Quaternion expected = Quaternion.of(n2, 0, 0, 0);
        assertClose(q.multiply(q.conjugate()), expected, EPS * 16);
        assertClose(q.conjugate().multiply(q), expected, EPS * 16);
    }

    @Property(tries = 500)
    void conjugateOfProductReversesOrder(@ForAll(supplier = AnyQuaternions.class) Quaternion p,
                                         @ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        assertClose(p.multiply(q).conjugate(), q.conjugate().multiply(p.conjugate()), EPS * 16);
    }

    @Property(tries = 500)
    void normIsMultiplicative(@ForAll(supplier = AnyQuaternions.class) Quaternion p,
                              @ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        assertThat(p.multiply(q).norm()).isCloseTo(p.norm() * q.norm(), within(EPS * 16));
    }

    @Property(tries = 300)
    void inverseUndoesTheProduct(@ForAll(supplier = AnyQuaternions.class) Quaternion q) {
        Assume.that(q.norm() > 0.1);
        assertClose(q.multiply(q.inverse()), Quaternion.IDENTITY, EPS * 100);
    }
}
