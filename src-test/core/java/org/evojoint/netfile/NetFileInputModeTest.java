package org.evojoint.netfile;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code io.inputMode}: written always (version 2), read back, and absent meaning the raw quaternion. */
class NetFileInputModeTest {

    @TempDir
    Path dir;

    private static NetFile net(InputMode mode) {
        Topology t = Topology.layered(4, 2, 4, Activation.TANH, Activation.IDENTITY);
        double[] p = new double[t.parameterCount()];
        for (int i = 0; i < p.length; i++) {
            p[i] = 0.1 * (i % 7) - 0.3;
        }
        return new NetFile(Network.of(t, p), TargetKind.CORRECTED, mode, Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 20),
                null);
    }

    @Test
    void theModeIsWrittenAndReadBack() throws Exception {
        for (InputMode mode : InputMode.values()) {
            Path f = dir.resolve(mode.label() + ".json");
            net(mode).write(f);

            ObjectNode doc = (ObjectNode) Json.parse(Files.readString(f));

            // a direction net is version 6, the mode's label being new there; the others as before it
            assertThat(doc.get("version").asInt()).isEqualTo(mode == InputMode.DIRECTION ? 6 : 2);
            assertThat(doc.get("io").get("inputMode").asText()).isEqualTo(mode.label());
            assertThat(NetFile.read(f)).isEqualTo(net(mode));
        }
    }

    @Test
    void aFileWithoutTheKeyAsEveryVersionOneFileFeedsTheQuaternion() throws Exception {
        ObjectNode doc = net(InputMode.SWING).toJson();
        ((ObjectNode) doc.get("io")).remove("inputMode");
        ObjectNode v1 = doc.deepCopy().put("version", 1);

        assertThat(NetFile.fromJson(doc, dir).inputMode()).isEqualTo(InputMode.QUATERNION);
        assertThat(NetFile.fromJson(v1, dir).inputMode()).isEqualTo(InputMode.QUATERNION);
        assertThat(NetFile.fromJson(v1, dir).network()).isEqualTo(net(InputMode.SWING).network());
    }
}
