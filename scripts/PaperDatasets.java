import java.util.Arrays;
import java.util.Locale;

import org.evojoint.constraint.ConeConstraint;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.DatasetGenerator;
import org.evojoint.dataset.DatasetSpec;
import org.evojoint.dataset.HemisphereMode;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.Pca;
import org.evojoint.dataset.PcaConvention;
import org.evojoint.dataset.SamplerSpec;
import org.evojoint.quaternion.Vec3;

/**
 * The measurements of docs/paper-datasets.md: the paper sampler's PCA against the radius in both conventions, the
 * ambiguous against the non-ambiguous dataset, and the spread of Table II's figure over seeds. Run by
 * scripts/paper-datasets.sh (a single-file program on the CLI jar's class path); deterministic.
 */
public final class PaperDatasets {

    private static final int N = 1000;

    public static void main(String[] args) {
        int seeds = args.length > 0 ? Integer.parseInt(args[0]) : 200;
        double[] radii = {10, 20, 30, 45, 60, 75, 90, 100, 120, 135, 150, 170};
        System.out.println("## PCA of the paper sampler's training split (1000 patterns, limb and cone about Y, seed 1)");
        System.out.println();
        System.out.println("| radius | valid | w < 0 | uncentred pop. var. | expected | PC1 to identity (unc.) | centred sample var. | PC1 to identity (centred) | 4th eigenvalue |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        for (double r : radii) {
            PatternSet s = set(Vec3.Y, r, HemisphereMode.AS_SAMPLED, 1, N);
            Pca u = Pca.of(s, PcaConvention.UNCENTRED), c = Pca.of(s, PcaConvention.CENTRED);
            System.out.printf(Locale.ROOT, "| %.0f° | %.1f %% | %.1f %% | %.1f | %.1f | %.1f° | %.1f | %.1f° | %s |%n", r,
                    100.0 * valid(s) / N, 100.0 * negativeW(s) / N, u.contributionPopulationVariance(), expected(r),
                    u.firstComponentAngleDeg(), c.contributionVariance(), c.firstComponentAngleDeg(),
                    u.eigenvalues()[3] == 0 && c.eigenvalues()[3] == 0 ? "0" : "not 0");
        }
        System.out.println();
        System.out.println("## Ambiguous (as-sampled) against non-ambiguous (canonical), same draws (seed 1)");
        System.out.println();
        System.out.println("| radius | mapped | centred: PC-matrix difference | centred: largest contribution change | uncentred: PC-matrix difference |");
        System.out.println("|---|---|---|---|---|");
        for (double r : radii) {
            PatternSet amb = set(Vec3.Y, r, HemisphereMode.AS_SAMPLED, 1, N);
            PatternSet non = set(Vec3.Y, r, HemisphereMode.CANONICAL, 1, N);
            Pca ca = Pca.of(amb), cn = Pca.of(non);
            Pca ua = Pca.of(amb, PcaConvention.UNCENTRED), un = Pca.of(non, PcaConvention.UNCENTRED);
            double dContribution = 0;
            for (int i = 0; i < 4; i++) {
                dContribution = Math.max(dContribution, Math.abs(ca.contributions()[i] - cn.contributions()[i]));
            }
            System.out.printf(Locale.ROOT, "| %.0f° | %d | %.4f | %.2f %% | %.4f |%n", r, negativeW(amb),
                    difference(ca, cn), dContribution, difference(ua, un));
        }
        System.out.println();
        System.out.printf(Locale.ROOT, "## Uncentred population variance over seeds 1 to %d (1000 patterns)%n%n", seeds);
        System.out.println("| sampler | radius | limb | mean | sd | min | 2.5 % | 97.5 % | max |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        for (Vec3 axis : new Vec3[] {Vec3.X, Vec3.Y, Vec3.Z}) {
            spread("paper", new SamplerSpec.Paper(2), axis, 90, seeds);
        }
        spread("paper", new SamplerSpec.Paper(2), Vec3.Y, 20, seeds);
        spread("paper", new SamplerSpec.Paper(2), Vec3.Y, 120, seeds);
        spread("swing", new SamplerSpec.Swing(), Vec3.Y, 20, seeds);
    }

    /** The uncentred figure's limit for swings uniform in angle on [0, 2r]: m = 1/2 + sin(2r) / 4r. */
    static double expected(double radiusDeg) {
        double big = Math.min(2 * Math.PI, 2 * Math.toRadians(radiusDeg));
        double m = 0.5 + Math.sin(big) / (2 * big), w = 100 * m, side = 50 * (1 - m);
        return ((w - 25) * (w - 25) + 2 * (side - 25) * (side - 25) + 625) / 4;
    }

    /** The length of the difference of the two 4x4 principal-component matrices (Fig. 9's measure). */
    static double difference(Pca a, Pca b) {
        double s = 0;
        for (int i = 0; i < 4; i++) {
            for (int k = 0; k < 4; k++) {
                double d = a.eigenvectors()[i][k] - b.eigenvectors()[i][k];
                s += d * d;
            }
        }
        return Math.sqrt(s);
    }

    static void spread(String name, SamplerSpec sampler, Vec3 axis, double r, int seeds) {
        double[] v = new double[seeds];
        double sum = 0, sq = 0;
        for (int k = 0; k < seeds; k++) {
            Joint joint = new Joint(Limb.along(axis), ConeConstraint.ofDegrees(axis, r));
            PatternSet s = DatasetGenerator.generate(joint, DatasetSpec.builder().sampler(sampler).splits(N, 0, 0)
                    .seed(k + 1).build()).train();
            v[k] = Pca.of(s, PcaConvention.UNCENTRED).contributionPopulationVariance();
            sum += v[k];
            sq += v[k] * v[k];
        }
        Arrays.sort(v);
        double mean = sum / seeds, sd = Math.sqrt((sq - seeds * mean * mean) / (seeds - 1));
        System.out.printf(Locale.ROOT, "| %s | %.0f° | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |%n", name, r,
                axis.x() == 1 ? "X" : axis.y() == 1 ? "Y" : "Z", mean, sd, v[0], v[(int) (0.025 * seeds)],
                v[(int) Math.ceil(0.975 * seeds) - 1], v[seeds - 1]);
    }

    static PatternSet set(Vec3 axis, double r, HemisphereMode h, long seed, int n) {
        Joint joint = new Joint(Limb.along(axis), ConeConstraint.ofDegrees(axis, r));
        return DatasetGenerator.generate(joint, DatasetSpec.builder().sampler(new SamplerSpec.Paper(2))
                .splits(n, 0, 0).hemisphere(h).seed(seed).build()).train();
    }

    static int valid(PatternSet s) {
        int k = 0;
        for (int i = 0; i < s.size(); i++) {
            k += s.valid(i) ? 1 : 0;
        }
        return k;
    }

    static int negativeW(PatternSet s) {
        int k = 0;
        for (int i = 0; i < s.size(); i++) {
            k += s.input(i).w() < 0 ? 1 : 0;
        }
        return k;
    }
}
