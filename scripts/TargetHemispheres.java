import java.util.Locale;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.quaternion.Vec3;

/**
 * The measurements of fact (e) in docs/paper-datasets.md: the paper sampler's ambiguous datasets (as sampled, both
 * sides of the hypersphere) with their targets on the input's hemisphere and on the canonical one, for both target
 * kinds. For every input, its nearest other input is found twice: in 4-D (what the network sees: {@code |q_i - q_j|}
 * smallest) and as a rotation ({@code min |q_i -+ q_j|} smallest, so {@code q} and {@code -q} are one point). The
 * table gives the largest and the mean jump {@code |t_i - t_j|} of the target between such neighbours, and how many
 * of them jump by more than 1; "across w = 0" keeps the 4-D pairs whose inputs' {@code w} have opposite signs. Run
 * by scripts/target-hemispheres.sh (a single-file program on the CLI jar's class path); deterministic.
 */
public final class TargetHemispheres {

    public static void main(String[] args) {
        int n = args.length > 0 ? Integer.parseInt(args[0]) : 1000;
        System.out.printf(Locale.ROOT, "## Paper sampler, cone about the limb (Y), as sampled, %d training patterns,"
                + " seed 1%n%n", n);
        System.out.println("| radius | target | hemisphere | inputs w < 0 | targets w < 0 | corrected w < 0"
                + " | 4-D neighbours: max jump | mean | > 1 | across w = 0: pairs | max jump | mean"
                + " | rotation neighbours: max jump | mean | > 1 |");
        System.out.println("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
        for (double r : new double[] {120, 150}) {
            for (TargetKind kind : TargetKind.values()) {
                for (TargetHemisphere h : TargetHemisphere.values()) {
                    row(r, kind, h, n);
                }
            }
        }
    }

    static void row(double r, TargetKind kind, TargetHemisphere h, int n) {
        Joint joint = new Joint(Limb.along(Vec3.Y), ConeConstraint.ofDegrees(Vec3.Y, r));
        PatternSet s = DatasetGenerator.generate(joint, DatasetSpec.builder().sampler(new SamplerSpec.Paper(2))
                .splits(n, 0, 0).hemisphere(HemisphereMode.AS_SAMPLED).target(kind).targetHemisphere(h).seed(1)
                .build()).train();
        double[][] q = s.inputs(), t = s.targets();
        int inNeg = 0, tNeg = 0, cNeg = 0;
        for (int i = 0; i < n; i++) {
            inNeg += q[0][i] < 0 ? 1 : 0;
            tNeg += t[0][i] < 0 ? 1 : 0;
            double cw = kind == TargetKind.CORRECTION
                    ? t[0][i] * q[0][i] - t[1][i] * q[1][i] - t[2][i] * q[2][i] - t[3][i] * q[3][i] : t[0][i];
            cNeg += cw < 0 ? 1 : 0;
        }
        Stats d4 = new Stats(), across = new Stats(), rot = new Stats();
        for (int i = 0; i < n; i++) {
            int near4 = -1, nearRot = -1;
            double best4 = Double.POSITIVE_INFINITY, bestRot = Double.POSITIVE_INFINITY;
            for (int j = 0; j < n; j++) {
                if (j == i) {
                    continue;
                }
                double minus = 0, plus = 0;
                for (int c = 0; c < 4; c++) {
                    minus += (q[c][i] - q[c][j]) * (q[c][i] - q[c][j]);
                    plus += (q[c][i] + q[c][j]) * (q[c][i] + q[c][j]);
                }
                if (minus < best4) {
                    best4 = minus;
                    near4 = j;
                }
                if (Math.min(minus, plus) < bestRot) {
                    bestRot = Math.min(minus, plus);
                    nearRot = j;
                }
            }
            double jump4 = jump(t, i, near4), jumpRot = jump(t, i, nearRot);
            d4.add(jump4);
            rot.add(jumpRot);
            if ((q[0][i] < 0) != (q[0][near4] < 0)) {
                across.add(jump4);
            }
        }
        System.out.printf(Locale.ROOT, "| %.0f° | %s | %s | %.1f %% | %.1f %% | %.1f %% | %.3f | %.3f | %d | %d"
                        + " | %s | %s | %.3f | %.3f | %d |%n", r, kind.label(), h.label(), 100.0 * inNeg / n, 100.0 * tNeg / n,
                100.0 * cNeg / n, d4.max, d4.mean(), d4.overOne, across.count,
                across.count == 0 ? "-" : String.format(Locale.ROOT, "%.3f", across.max),
                across.count == 0 ? "-" : String.format(Locale.ROOT, "%.3f", across.mean()), rot.max, rot.mean(),
                rot.overOne);
    }

    static double jump(double[][] t, int i, int j) {
        double s = 0;
        for (int c = 0; c < 4; c++) {
            s += (t[c][i] - t[c][j]) * (t[c][i] - t[c][j]);
        }
        return Math.sqrt(s);
    }

    static final class Stats {
        int count, overOne;
        double max, sum;

        void add(double v) {
            count++;
            sum += v;
            max = Math.max(max, v);
            overOne += v > 1 ? 1 : 0;
        }

        double mean() {
            return count == 0 ? Double.NaN : sum / count;
        }
    }
}
