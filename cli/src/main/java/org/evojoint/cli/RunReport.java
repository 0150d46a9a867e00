package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

import org.evojoint.config.RunConfig;
import org.evojoint.dataset.Split;
import org.evojoint.metrics.Confusion;
import org.evojoint.metrics.DeadZone;
import org.evojoint.metrics.ErrorReport;

/** Prints the per-split metrics of a run result as a table, and its dead zone. */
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

    /**
     * The dead zone a run calibrated ({@code training.deadZone}) and, where the tail cap bound on it, what it cut
     * off; nothing for a run without one.
     */
    static void deadZone(PrintWriter w, RunConfig config, DeadZone zone, Optional<DeadZone.Tail> tail) {
        if (config.training().deadZone().isEmpty() || !zone.active()) {
            return;
        }
        double percentile = config.training().deadZone().get().percentile();
        w.printf(Locale.ROOT, "dead zone %s to %s deg (training.deadZone)%n", EvalReport.plain(zone.startDeg()),
                EvalReport.plain(zone.endDeg()));
        tail.ifPresent(t -> tail(w, percentile, t));
    }

    /**
     * Says that the tail cap bound on a zone's calibration: by how much, and the share of valid patterns the zone
     * leaves as the network turns them (docs/valid-poses.md).
     */
    static void tail(PrintWriter w, double percentile, DeadZone.Tail t) {
        w.printf(Locale.ROOT, "the cap bound: the %s-th percentile is %.3f deg, %.1f times the 90th (%.3f deg); %.2f %%"
                + " of the valid patterns are turned by more than the zone's end and are left as the network turns"
                + " them: it is wrong on part of the valid region (see docs/valid-poses.md)%n",
                EvalReport.plain(percentile), t.percentileDeg(), t.percentileDeg() / t.bulkDeg(), t.bulkDeg(),
                100 * t.shareBeyond());
    }
}
