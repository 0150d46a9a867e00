package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.Map;

import org.evojoint.dataset.Split;
import org.evojoint.metrics.Confusion;
import org.evojoint.metrics.ErrorReport;

/** Prints the per-split metrics of a run result as a table. */
final class RunReport {

    private RunReport() {
    }

    static void metricsTable(PrintWriter w, Map<Split, ErrorReport> metrics) {
        w.printf(Locale.ROOT, "  %-10s %8s %11s %11s %10s %10s %9s %9s %7s %7s %7s %7s%n", "split", "patterns",
                "SSE", "MSE", "mean pyth", "max pyth", "mean deg", "max deg", "TP", "FP", "TN", "FN");
        metrics.forEach((split, m) -> {
            Confusion c = m.confusion();
            w.printf(Locale.ROOT, "  %-10s %8d %11.5g %11.4e %10.5f %10.5f %9.4f %9.3f %7d %7d %7d %7d%n",
                    split.label(), m.patterns(), m.sse(), m.mse(), m.meanPythagorean(), m.maxPythagorean(),
                    m.meanAngularDeg(), m.maxAngularDeg(), c.truePositive(), c.falsePositive(), c.trueNegative(),
                    c.falseNegative());
        });
        EvalReport.both(w, metrics);
    }
}
