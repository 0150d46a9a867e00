package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.DeadZone;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The boundary jump against what geometry says: on a cone about the limb axis the pair's points lie on one
 * meridian, so the exact correction moves their corrected orientations apart by exactly delta (the inner point
 * stays, the outer one comes back to the boundary) and the identity "network" by 2 delta; a network turning by 3
 * degrees at the boundary, behind a dead zone, jumps by about 3 degrees when the zone is hard (nearly zero width)
 * and not when it is smooth.
 */
class BoundaryJumpTest {

    private static final ConstraintConfig CONE = new ConstraintConfig.Cone(Vec3.Y, 30);

    /** A net whose outputs are the constant {@code k}: no links, biases k. */
    private static NetFile constant(Quaternion k, ConstraintConfig c) {
        Topology t = new Topology(4, 4, new Activation[] {null, null, null, null, Activation.IDENTITY,
            Activation.IDENTITY, Activation.IDENTITY, Activation.IDENTITY}, null, null, new int[0], new int[0]);
        double[] p = new double[t.parameterCount()];
        double[] kk = k.toArray();
        for (int j = 4; j < 8; j++) {
            p[t.biasIndex(j)] = kk[j - 4];
        }
        return new NetFile(Network.of(t, p), TargetKind.CORRECTION, Vec3.Y, c, null);
    }

    @Test
    void theExactCorrectionMovesByDeltaAndTheIdentityByTwiceDelta() {
        BoundaryJump j = BoundaryJump.measure(new NetworkCorrector(constant(Quaternion.IDENTITY, CONE)), 500, 0.05, 3);

        assertThat(j.pairs() + j.skipped()).isEqualTo(500);
        assertThat(j.pairs()).isGreaterThan(490);
        assertThat(j.meanExactDeg()).isCloseTo(0.05, within(1e-6));
        assertThat(j.maxExactDeg()).isCloseTo(0.05, within(1e-6));
        assertThat(j.meanNetDeg()).isCloseTo(0.1, within(1e-6));
        assertThat(j.maxNetDeg()).isCloseTo(0.1, within(1e-6));
        assertThat(j.deltaDeg()).isEqualTo(0.05);
    }

    @Test
    void aPolygonsPairsStraddleItsBoundary() {
        ConstraintConfig square = new ConstraintConfig.Polygon(Vec3.Y, List.of(new Vec3(0.5, 1, 0.5),
                new Vec3(-0.5, 1, 0.5), new Vec3(-0.5, 1, -0.5), new Vec3(0.5, 1, -0.5)));
        BoundaryJump j = BoundaryJump.measure(new NetworkCorrector(constant(Quaternion.IDENTITY, square)), 500, 0.05,
                4);
        assertThat(j.pairs()).isGreaterThan(400);
        // a pure swing pair 0.1 degree apart, the inner one unchanged and the outer one moved to the boundary
        assertThat(j.maxExactDeg()).isLessThan(0.1);
        assertThat(j.meanExactDeg()).isGreaterThan(0.049);
        assertThat(j.meanNetDeg()).isCloseTo(0.1, within(1e-3));
    }

    @Test
    void aHardDeadZoneJumpsByItsWidthAndASmoothOneDoesNot() {
        // a net turning about Z by 2 atan(beta - 10 w): 3 degrees on the cone's boundary (w = cos 15 degrees),
        // 0.13 degree less at the inner point of a pair and more at the outer one
        Topology t = new Topology(4, 4, new Activation[] {null, null, null, null, Activation.IDENTITY,
            Activation.IDENTITY, Activation.IDENTITY, Activation.IDENTITY}, null, null, new int[] {0}, new int[] {7});
        double[] p = new double[t.parameterCount()];
        p[t.biasIndex(4)] = 1;
        p[t.biasIndex(7)] = Math.tan(Math.toRadians(1.5)) + 10 * Math.cos(Math.toRadians(15));
        p[t.linkIndex(0, 7)] = -10;
        NetFile net = new NetFile(Network.of(t, p), TargetKind.CORRECTION, Vec3.Y, CONE, null);

        BoundaryJump none = BoundaryJump.measure(new NetworkCorrector(net), 300, 0.05, 5);
        BoundaryJump hard = BoundaryJump.measure(new NetworkCorrector(net.withDeadZone(new DeadZone(2.999, 3.001))),
                300, 0.05, 5);
        BoundaryJump smooth = BoundaryJump.measure(new NetworkCorrector(net.withDeadZone(new DeadZone(1, 6))), 300,
                0.05, 5);

        assertThat(none.maxNetDeg()).isBetween(0.2, 0.45);
        assertThat(hard.meanNetDeg()).isBetween(2.8, 3.3); // the inner point left alone, the outer turned by 3.13
        assertThat(smooth.maxNetDeg()).isLessThan(0.5);
        assertThat(hard.meanExactDeg()).isEqualTo(none.meanExactDeg()).isEqualTo(smooth.meanExactDeg());
    }

    @Test
    void badArgumentsAreRefused() {
        NetworkCorrector c = new NetworkCorrector(constant(Quaternion.IDENTITY, CONE));
        assertThatThrownBy(() -> BoundaryJump.measure(c, 0, 0.05, 1)).hasMessageContaining("at least 1 draw");
        assertThatThrownBy(() -> BoundaryJump.measure(c, 10, 0, 1)).hasMessageContaining("(0, 5] degrees");
    }
}
