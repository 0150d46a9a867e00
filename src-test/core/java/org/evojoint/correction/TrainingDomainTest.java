package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConfigWriter;
import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.io.Json;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Vec3;
import org.evojoint.testing.Samples;
import org.junit.jupiter.api.Test;

/** Inputs outside what a net was trained on are counted, with the reason, from the net's provenance. */
class TrainingDomainTest {

    private static NetFile net(InputMode mode, String datasetJson) throws Exception {
        Topology t = Topology.layered(4, 2, 4, Activation.LOGISTIC, Activation.IDENTITY);
        ObjectNode prov = JsonNodeFactory.instance.objectNode();
        if (datasetJson != null) {
            ObjectNode cfg = (ObjectNode) Json.parse(ConfigWriter.toJsonString(ConfigReader.read(Samples.file(
                    Samples.REGULAR))));
            ((ObjectNode) cfg.get("dataset")).setAll((ObjectNode) Json.parse(datasetJson));
            prov.set("config", cfg);
        }
        return new NetFile(Network.of(t, new double[t.parameterCount()]), TargetKind.CORRECTION, mode, Vec3.Y,
                new ConstraintConfig.Cone(Vec3.Y, 20), prov);
    }

    private static TrainingDomain.Counter count(NetFile nf, Quaternion... qs) {
        TrainingDomain.Counter c = TrainingDomain.of(nf).counter(nf.limbAxis());
        for (Quaternion q : qs) {
            c.add(q.w(), q.x(), q.y(), q.z());
        }
        return c;
    }

    private static final Quaternion SWING = Quaternion.fromAxisAngle(Vec3.X, 1.0);
    private static final Quaternion TWISTED = SWING.multiply(Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(30)));

    @Test
    void aRawNetTrainedOnSwingsCountsTwistsAndTheOtherHemisphere() throws Exception {
        NetFile nf = net(InputMode.QUATERNION, "{\"sampler\": \"swing\", \"hemisphere\": \"as-sampled\"}");

        TrainingDomain.Counter c = count(nf, SWING, TWISTED, SWING.negate(), TWISTED.negate());

        assertThat(c.seen()).isEqualTo(4);
        assertThat(c.outside()).isEqualTo(3);
        assertThat(c.twisted()).isEqualTo(2);
        assertThat(c.negativeW()).isEqualTo(2);
        assertThat(c.warning("net.json")).isEqualTo("warning: 3 of 4 inputs lie outside what net.json was trained on"
                + " (pure swings (no twist about the limb) with w >= 0, fed as given: io.inputMode quaternion): 2 with"
                + " twist about the limb, 2 with w < 0; its corrections of them are unreliable (a net in swing mode"
                + " handles any orientation)");
    }

    @Test
    void aBoundaryShareInTheProvenanceChangesNothingAboutTheDomain() throws Exception {
        // the share reweights the training split within the sampler's support: the same inputs are outside
        String dataset = "{\"sampler\": \"swing-twist\", \"twistRangeDeg\": [-45, 45], \"hemisphere\": \"both\"";
        NetFile plain = net(InputMode.QUATERNION, dataset + "}");
        NetFile focused = net(InputMode.QUATERNION, dataset + ", \"boundaryShare\": 0.5, \"boundaryBandDeg\": 5}");
        Quaternion far = SWING.multiply(Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(60)));

        assertThat(ConfigReader.fromJson(focused.provenance().get("config")).dataset().boundaryFocus()).isPresent();
        assertThat(TrainingDomain.of(focused)).isEqualTo(TrainingDomain.of(plain));
        assertThat(TrainingDomain.of(focused).known()).isTrue();
        TrainingDomain.Counter c = count(focused, SWING, TWISTED, far, far.negate());
        assertThat(c.twisted()).isEqualTo(2);
        assertThat(c.warning("net.json")).isEqualTo(count(plain, SWING, TWISTED, far, far.negate()).warning("net.json"))
                .doesNotContain("boundary");
    }

    @Test
    void theTrainedTwistRangeAndHemisphereCount() throws Exception {
        NetFile nf = net(InputMode.QUATERNION,
                "{\"sampler\": \"swing-twist\", \"twistRangeDeg\": [-45, 45], \"hemisphere\": \"both\"}");
        Quaternion far = SWING.multiply(Quaternion.fromAxisAngle(Vec3.Y, Math.toRadians(60)));

        TrainingDomain.Counter c = count(nf, SWING, TWISTED, TWISTED.negate(), far, far.negate());

        assertThat(c.twisted()).isEqualTo(2);
        assertThat(c.negativeW()).isZero();
    }

    @Test
    void nothingIsOutsideForASwingNetAUniformOneOrOneWithoutProvenance() throws Exception {
        Quaternion[] all = {SWING, TWISTED, TWISTED.negate()};

        assertThat(count(net(InputMode.SWING, "{\"sampler\": \"swing\"}"), all).outside()).isZero();
        assertThat(count(net(InputMode.QUATERNION, "{\"sampler\": \"uniform\"}"), all).outside()).isZero();
        assertThat(count(net(InputMode.QUATERNION, null), all).outside()).isZero();
        assertThat(count(net(InputMode.QUATERNION, null), all).warning("n")).isNull();
    }

    @Test
    void aPureSwingWithRoundingIsInside() throws Exception {
        Quaternion s = Quaternion.between(Vec3.Y, new Vec3(0.3, 0.4, 0.5).normalize());
        Quaternion rounded = new Quaternion(s.w(), s.x(), 1e-17, s.z());

        assertThat(count(net(InputMode.QUATERNION, "{\"sampler\": \"swing\"}"), s, rounded).outside()).isZero();
    }
}
