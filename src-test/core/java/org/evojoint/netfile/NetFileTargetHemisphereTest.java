package org.evojoint.netfile;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code io.targetHemisphere}: a net trained on the canonical sheet says so (version 3), and every other net is
 * written as before the key (version 2, without it).
 */
class NetFileTargetHemisphereTest {

    @TempDir
    Path dir;

    private static NetFile net(TargetHemisphere h) {
        Topology t = Topology.layered(4, 2, 4, Activation.TANH, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = 0.1 * (i % 5) - 0.2;
        }
        return new NetFile(Network.of(t, p), TargetKind.CORRECTION, h, InputMode.QUATERNION, Vec3.Y,
                new ConstraintConfig.Cone(Vec3.Y, 120), null);
    }

    @Test
    void aCanonicalNetIsVersionThreeAndSaysSo() throws Exception {
        Path f = dir.resolve("canonical.json");
        net(TargetHemisphere.CANONICAL).write(f);

        ObjectNode doc = (ObjectNode) Json.parse(Files.readString(f));

        assertThat(doc.get("version").asInt()).isEqualTo(3);
        assertThat(doc.get("io").get("targetHemisphere").asText()).isEqualTo("canonical");
        assertThat(NetFile.read(f)).isEqualTo(net(TargetHemisphere.CANONICAL));
    }

    @Test
    void anInputSheetNetIsWrittenAsBeforeTheKey() throws Exception {
        NetFile input = net(TargetHemisphere.INPUT);
        ObjectNode doc = input.toJson();

        assertThat(doc.get("version").asInt()).isEqualTo(2);
        assertThat(doc.get("io").has("targetHemisphere")).isFalse();
        assertThat(Json.write(doc)).isEqualTo(Json.write(new NetFile(input.network(), input.target(),
                input.inputMode(), input.limbAxis(), input.constraint(), null).toJson()));
        // a version-3 file may spell the default out
        ObjectNode v3 = doc.deepCopy().put("version", 3);
        ((ObjectNode) v3.get("io")).put("targetHemisphere", "input");
        assertThat(NetFile.fromJson(v3, dir)).isEqualTo(input);
        ((ObjectNode) v3.get("io")).remove("targetHemisphere");
        assertThat(NetFile.fromJson(v3, dir).targetHemisphere()).isEqualTo(TargetHemisphere.INPUT);
    }
}
