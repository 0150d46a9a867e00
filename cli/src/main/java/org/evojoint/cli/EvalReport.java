package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.Map;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.dataset.Split;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.Confusion;
import org.evojoint.metrics.ErrorReport;

/** Text and JSON renderings of a network's metrics per split. */
final class EvalReport {

    private EvalReport() {
    }

    /** Two tables, errors and classification: one row each would not fit a terminal. */
    static void print(PrintWriter w, String title, NetFile nf, Map<Split, ErrorReport> reports) {
        double threshold = reports.values().iterator().next().thresholdDeg(); // the same for every split
        w.printf(Locale.ROOT, "%s%n  target %s%s, input mode %s, limb %s, %s%n", title, nf.target().label(),
                DatasetCommand.hemisphereNote(nf.targetHemisphere()), nf.inputMode().label(), nf.limbAxis(),
                nf.joint().constraint());
        w.printf(Locale.ROOT, "  %-10s %9s %13s %13s %13s %13s %13s %13s%n", "split", "patterns", "SSE", "MSE",
                "mean pyth", "max pyth", "mean ang deg", "max ang deg");
        reports.forEach((s, r) -> w.printf(Locale.ROOT, "  %-10s %9d %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g%n",
                s.label(), r.patterns(), r.sse(), r.mse(), r.meanPythagorean(), r.maxPythagorean(),
                r.meanAngularDeg(), r.maxAngularDeg()));
        both(w, reports);
        w.printf(Locale.ROOT, "  validity (invalid = positive; the network corrects when it turns by more than %s deg)%n",
                plain(threshold));
        w.printf(Locale.ROOT, "  %-10s %9s %9s %9s %9s %9s%n", "split", "TP", "FP", "TN", "FN", "accuracy");
        reports.forEach((s, r) -> {
            Confusion c = r.confusion();
            w.printf(Locale.ROOT, "  %-10s %9d %9d %9d %9d %8.2f%%%n", s.label(), c.truePositive(),
                    c.falsePositive(), c.trueNegative(), c.falseNegative(), 100 * c.accuracy());
        });
    }

    /**
     * The endpoint (Pythagorean) error and the 4-D quaternion distance, each for the unit output and the output
     * as it is (docs/datasets.md#metrics): the two measures the paper uses, in one table to compare.
     */
    static void both(PrintWriter w, Map<Split, ErrorReport> reports) {
        w.printf(Locale.ROOT, "  %-10s %13s %13s %13s %13s %13s %13s %13s %13s%n", "split", "mean pyth", "max pyth",
                "mean pyth raw", "max pyth raw", "mean 4d", "max 4d", "mean 4d raw", "max 4d raw");
        reports.forEach((s, r) -> w.printf(Locale.ROOT,
                "  %-10s %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g %13.6g%n", s.label(),
                r.meanPythagorean(), r.maxPythagorean(), r.meanPythagoreanRaw(), r.maxPythagoreanRaw(),
                r.meanDistance4d(), r.maxDistance4d(), r.meanDistance4dRaw(), r.maxDistance4dRaw()));
    }

    /** 1 rather than 1.0, 0.25 as it is. */
    static String plain(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }

    /** {@code {"train": {metrics}, "validation": ..., "test": ...}}, non-empty splits only. */
    static ObjectNode json(Map<Split, ErrorReport> reports) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        reports.forEach((s, r) -> o.set(s.label(), ErrorReportJson.of(r)));
        return o;
    }
}
