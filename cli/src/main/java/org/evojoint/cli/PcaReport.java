package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.dataset.Pca;

/** Text and JSON renderings of a {@link Pca}. */
final class PcaReport {

    private PcaReport() {
    }

    static void print(PrintWriter out, String title, Pca pca) {
        out.printf(Locale.ROOT, "%s (%d patterns)%n", title, pca.patterns());
        out.printf(Locale.ROOT, "  %-9s %12s %13s   %s%n", "component", "eigenvalue", "contribution",
                "eigenvector (w, x, y, z)");
        for (int i = 0; i < 4; i++) {
            double[] v = pca.eigenvectors()[i];
            out.printf(Locale.ROOT, "  %-9d %12.6g %12.3f%%   (%+.6f, %+.6f, %+.6f, %+.6f)%n", i + 1,
                    pca.eigenvalues()[i], pca.contributions()[i], clean(v[0]), clean(v[1]), clean(v[2]), clean(v[3]));
        }
        out.printf(Locale.ROOT, "  variance of the contributions: %.4f%n", pca.contributionVariance());
        out.printf(Locale.ROOT, "  population variance of the contributions: %.4f%n",
                pca.contributionPopulationVariance());
        out.printf(Locale.ROOT, "  rotation between the first component and the identity: %.4f deg%n",
                pca.firstComponentAngleDeg());
        out.printf(Locale.ROOT, "  rotation between each component and the identity: %.4f, %.4f, %.4f, %.4f deg%n",
                pca.angleToIdentityDeg(0), pca.angleToIdentityDeg(1), pca.angleToIdentityDeg(2),
                pca.angleToIdentityDeg(3));
    }

    /** Values that round to zero at six decimals print as +0.000000, never as -0.000000. */
    private static double clean(double v) {
        return Math.abs(v) < 5e-7 ? 0.0 : v;
    }

    static ObjectNode json(Pca pca) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode o = f.objectNode();
        o.put("patterns", pca.patterns());
        o.put("convention", pca.convention().label());
        ArrayNode mean = o.putArray("mean");
        for (double m : pca.mean()) {
            mean.add(m);
        }
        ArrayNode comps = o.putArray("components");
        for (int i = 0; i < 4; i++) {
            ObjectNode c = comps.addObject();
            c.put("eigenvalue", pca.eigenvalues()[i]);
            c.put("contributionPercent", pca.contributions()[i]);
            c.put("angleToIdentityDeg", pca.angleToIdentityDeg(i));
            ArrayNode v = c.putArray("eigenvector");
            for (double x : pca.eigenvectors()[i]) {
                v.add(x);
            }
        }
        o.put("contributionVariance", pca.contributionVariance());
        o.put("contributionPopulationVariance", pca.contributionPopulationVariance());
        o.put("firstComponentAngleDeg", pca.firstComponentAngleDeg());
        return o;
    }
}
