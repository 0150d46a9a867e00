package org.evojoint.correction;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetKind;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Quaternion;
import org.evojoint.quaternion.Sampling;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.testing.Nets;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A file corrected in chunks: every row as the single comparison gives it, whatever the chunk boundaries. */
class BatchCorrectionTest {

    @TempDir
    Path dir;

    @Test
    void addedColumnsArePrefixedOnlyWhenAnInputColumnHasTheirName() {
        assertThat(BatchCorrection.addedColumns(List.of("frame", "w", "x", "y", "z"))).isEqualTo(BatchCorrection.ADDED);
        assertThat(BatchCorrection.addedColumns(List.of("split", "in_w", "in_x", "in_y", "in_z", "out_w", "out_x",
                "out_y", "out_z", "valid"))).startsWith("correct_net_w,correct_net_x,").endsWith(",correct_net_invalid");
        String once = BatchCorrection.addedColumns(List.of("w", "x", "y", "z", "valid"));
        List<String> again = new java.util.ArrayList<>(List.of("w", "x", "y", "z", "valid"));
        again.addAll(List.of(once.split(",")));
        assertThat(BatchCorrection.addedColumns(again)).as("the output of an earlier correction, corrected again")
                .startsWith("correct_correct_net_w,");
    }

    @Test
    void rowsAcrossChunkBoundariesAreEachTheSingleComparison() throws Exception {
        int n = BatchCorrection.CHUNK * 2 + 37;
        SplittableRandom rnd = new SplittableRandom(8);
        StringBuilder sb = new StringBuilder("\n\nframe,w,x,y,z,valid\n");
        Quaternion[] qs = new Quaternion[n];
        for (int i = 0; i < n; i++) {
            qs[i] = Sampling.rotation(rnd);
            sb.append(i).append(',').append(qs[i].w()).append(',').append(qs[i].x()).append(',').append(qs[i].y())
                    .append(',').append(qs[i].z()).append(",x\n");
            if (i % 1000 == 0) {
                sb.append('\n');
            }
        }
        Path in = Files.writeString(dir.resolve("in.csv"), sb), out = dir.resolve("out.csv");
        Rng rng = Rng.seeded(3);
        Topology t = Nets.randomTopology(rng, 4, 0.7, false);
        NetFile nf = new NetFile(Network.of(t, Nets.randomParams(t, 2, rng)), TargetKind.CORRECTED, InputMode.SWING,
                Vec3.Y, new ConstraintConfig.Cone(Vec3.Y, 20), null);

        BatchCorrection.Summary s = BatchCorrection.run(nf, "net", in, out, false);

        List<String> lines = Files.readAllLines(out);
        assertThat(lines.get(0)).isEqualTo("frame,w,x,y,z,valid," + s.addedColumns());
        assertThat(s.addedColumns()).startsWith("correct_");
        assertThat(lines).hasSize(n + 1);
        assertThat(s.rows()).isEqualTo(n);
        NetworkCorrector single = new NetworkCorrector(nf);
        double angles = 0;
        int invalid = 0;
        for (int i = 0; i < n; i++) {
            String[] f = lines.get(i + 1).split(",");
            assertThat(f[0]).isEqualTo(Integer.toString(i));
            CorrectionComparison c = single.compare(qs[i]);
            assertThat(Double.parseDouble(f[6])).isEqualTo(c.netCorrected().w());
            assertThat(Double.parseDouble(f[9])).isEqualTo(c.netCorrected().z());
            assertThat(Double.parseDouble(f[10])).isEqualTo(c.exact().corrected().w());
            assertThat(Double.parseDouble(f[14])).isEqualTo(c.angleDeg());
            assertThat(Double.parseDouble(f[15])).isEqualTo(c.endpointDistance());
            assertThat(f[16]).isEqualTo(c.exact().valid() ? "1" : "0");
            assertThat(f[17]).isEqualTo(c.networkInvalid() ? "1" : "0");
            angles += c.angleDeg();
            invalid += c.exact().valid() ? 0 : 1;
        }
        assertThat(s.invalid()).isEqualTo(invalid);
        assertThat(s.meanAngleDeg()).isCloseTo(angles / n, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(s.outside()).as("a swing-mode net takes any orientation").isZero();
        assertThat(s.warning()).isNull();
    }
}
