package org.evojoint.netfile;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.metrics.DeadZone;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code io.deadZone}: a net with a dead zone is written as version 4 with the key and reads back equal; every
 * other net is written as before the key (version 2 or 3, without it), also after its zone is removed. The
 * refusals (a zone in an older version, a bad zone) are in {@link NetFileErrorsTest}.
 */
class NetFileDeadZoneTest {

    @TempDir
    Path dir;

    private static NetFile net(TargetHemisphere h) {
        Topology t = Topology.layered(4, 2, 4, Activation.TANH, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = 0.1 * (i % 5) - 0.2;
        }
        return new NetFile(Network.of(t, p), TargetKind.CORRECTION, h, InputMode.SWING, Vec3.Y,
                new ConstraintConfig.Cone(Vec3.Y, 40), null);
    }

    @Test
    void aNetWithADeadZoneIsVersionFourAndReadsBackEqual() throws Exception {
        for (TargetHemisphere h : TargetHemisphere.values()) {
            NetFile zoned = net(h).withDeadZone(new DeadZone(3.3036207696826376, 6.607241539365275));
            Path f = dir.resolve(h.label() + ".json");
            zoned.write(f);
            ObjectNode doc = (ObjectNode) Json.parse(Files.readString(f));

            assertThat(doc.get("version").asInt()).isEqualTo(4);
            assertThat(doc.get("io").get("deadZone").get("startDeg").asDouble()).isEqualTo(3.3036207696826376);
            assertThat(doc.get("io").get("deadZone").get("endDeg").asDouble()).isEqualTo(6.607241539365275);
            assertThat(doc.get("io").has("targetHemisphere")).isEqualTo(h == TargetHemisphere.CANONICAL);
            NetFile back = NetFile.read(f);
            assertThat(back).isEqualTo(zoned);
            assertThat(back.deadZone()).isEqualTo(new DeadZone(3.3036207696826376, 6.607241539365275));
            assertThat(Json.write(back.toJson())).isEqualTo(Files.readString(f));
        }
    }

    @Test
    void aNetWithoutADeadZoneIsWrittenAsBeforeTheKey() {
        for (TargetHemisphere h : TargetHemisphere.values()) {
            NetFile plain = net(h);
            NetFile removed = plain.withDeadZone(new DeadZone(1, 2)).withDeadZone(DeadZone.NONE);
            ObjectNode doc = removed.toJson();

            assertThat(plain.deadZone()).isEqualTo(DeadZone.NONE);
            assertThat(doc.get("version").asInt()).isEqualTo(h == TargetHemisphere.INPUT ? 2 : 3);
            assertThat(doc.get("io").has("deadZone")).isFalse();
            assertThat(Json.write(doc)).isEqualTo(Json.write(plain.toJson()));
            assertThat(NetFile.fromJson(doc, Path.of("n.json")).deadZone()).isEqualTo(DeadZone.NONE);
        }
    }

    @Test
    void theBundledNetsCarryTheZonesTheirRunsCalibrated() {
        for (String s : new String[] {"regular-cone-20", "irregular-shoulder", "irregular-shoulder-3-layers"}) {
            NetFile net = NetFile.read(org.evojoint.testing.Samples.dir().resolve("nets").resolve(s + ".net.json"));
            // the samples ask for "deadZone": {}: the 99.5th percentile of the valid turns, an end twice the start
            assertThat(net.deadZone().active()).as(s).isTrue();
            assertThat(net.deadZone().endDeg()).as(s).isCloseTo(2 * net.deadZone().startDeg(), within(1e-12));
            // fed the limb direction (the default since issue 9's stage four): version 6
            assertThat(net.toJson().get("version").asInt()).as(s).isEqualTo(6);
        }
    }
}
