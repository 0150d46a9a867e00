package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.Map;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.constraint.Steepness;
import org.evojoint.correction.BoundaryJump;
import org.evojoint.dataset.Split;
import org.evojoint.experiment.ErrorReportJson;
import org.evojoint.netfile.NetFile;
import org.evojoint.metrics.Confusion;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.ValidTurns;

/** Text and JSON renderings of a network's metrics per split. */
final class EvalReport {

    private EvalReport() {
    }

    /**
     * {@link #print(PrintWriter, String, NetFile, Map)}, then the errors of the invalid and the valid patterns
     * apart, the turns of the valid orientations per split, the
     * dead zone applied (when the net has one) and the boundary jump (when measured, else null).
     */
    static void print(PrintWriter w, String title, NetFile nf, Map<Split, ErrorReport> reports,
                      Map<Split, ErrorReport[]> byClass, Map<Split, ErrorReport[]> bySteepness,
                      Map<Split, ValidTurns> turns, BoundaryJump jump) {
        print(w, title, nf, reports);
        w.printf(Locale.ROOT, "  by class: invalid patterns, then valid ones%n");
        pairs(w, "invalid", "valid", byClass);
        w.printf(Locale.ROOT, "  by steepness: patterns where the exact correction is steep or jumps (a neighbour"
                + " %s deg away corrected more than %s times as far; no network can follow a jump), then the others%n",
                plain(Steepness.DEFAULT_DELTA_DEG), plain(Steepness.FACTOR));
        pairs(w, "steep", "others", bySteepness);
        w.printf(Locale.ROOT, "  turns of valid orientations, degrees%s%n", nf.deadZone().active()
                ? String.format(Locale.ROOT, " (dead zone %s to %s deg applied)", plain(nf.deadZone().startDeg()),
                        plain(nf.deadZone().endDeg()))
                : "");
        w.printf(Locale.ROOT, "  %-10s %9s %11s %11s %11s %11s %11s%n", "split", "valid", "median", "90th", "99th",
                "max", "< " + plain(ValidTurns.SMALL_DEG));
        turns.forEach((s, t) -> w.printf(Locale.ROOT, "  %-10s %9d %11.4g %11.4g %11.4g %11.4g %10.2f%%%n",
                s.label(), t.count(), t.medianDeg(), t.p90Deg(), t.p99Deg(), t.maxDeg(), 100 * t.shareBelow()));
        if (jump != null) {
            w.printf(Locale.ROOT, "  boundary jump (%d pairs %s deg either side of the boundary, %d draws skipped):"
                    + " network mean %.4g max %.4g deg, exact mean %.4g max %.4g deg%n", jump.pairs(),
                    plain(jump.deltaDeg()), jump.skipped(), jump.meanNetDeg(), jump.maxNetDeg(), jump.meanExactDeg(),
                    jump.maxExactDeg());
        }
    }

    /** Per split, two disjoint parts of it side by side: patterns, mean endpoint, 4-D and angular errors. */
    private static void pairs(PrintWriter w, String first, String second, Map<Split, ErrorReport[]> parts) {
        w.printf(Locale.ROOT, "  %-10s %9s %13s %13s %13s %9s %13s %13s %13s%n", "split", first, "mean pyth",
                "mean 4d", "mean ang deg", second, "mean pyth", "mean 4d", "mean ang deg");
        parts.forEach((s, r) -> w.printf(Locale.ROOT, "  %-10s %9d %13.6g %13.6g %13.6g %9d %13.6g %13.6g %13.6g%n",
                s.label(), r[0].patterns(), r[0].meanPythagorean(), r[0].meanDistance4d(), r[0].meanAngularDeg(),
                r[1].patterns(), r[1].meanPythagorean(), r[1].meanDistance4d(), r[1].meanAngularDeg()));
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

    /**
     * {@link #json(Map)} with each split's {@code invalidPatterns} and {@code validPatterns} (the metrics of each
     * class alone), {@code steepPatterns} and {@code otherPatterns} (where the exact correction is steep or jumps,
     * and elsewhere) and {@code validTurns} objects added, and with a top-level
     * {@code boundaryJump} object when {@code jump} is not null.
     */
    static ObjectNode json(Map<Split, ErrorReport> reports, Map<Split, ErrorReport[]> byClass,
                           Map<Split, ErrorReport[]> bySteepness, Map<Split, ValidTurns> turns, BoundaryJump jump) {
        ObjectNode o = json(reports);
        byClass.forEach((s, r) -> {
            ObjectNode split = (ObjectNode) o.get(s.label());
            split.set("invalidPatterns", ErrorReportJson.of(r[0]));
            split.set("validPatterns", ErrorReportJson.of(r[1]));
        });
        bySteepness.forEach((s, r) -> {
            ObjectNode split = (ObjectNode) o.get(s.label());
            split.set("steepPatterns", ErrorReportJson.of(r[0]));
            split.set("otherPatterns", ErrorReportJson.of(r[1]));
        });
        turns.forEach((s, t) -> {
            ObjectNode v = ((ObjectNode) o.get(s.label())).putObject("validTurns");
            v.put("count", t.count());
            v.put("medianDeg", t.medianDeg());
            v.put("p90Deg", t.p90Deg());
            v.put("p99Deg", t.p99Deg());
            v.put("maxDeg", t.maxDeg());
            v.put("shareBelow025Deg", t.shareBelow());
        });
        if (jump != null) {
            ObjectNode j = o.putObject("boundaryJump");
            j.put("pairs", jump.pairs());
            j.put("skipped", jump.skipped());
            j.put("deltaDeg", jump.deltaDeg());
            j.put("meanNetDeg", jump.meanNetDeg());
            j.put("maxNetDeg", jump.maxNetDeg());
            j.put("meanExactDeg", jump.meanExactDeg());
            j.put("maxExactDeg", jump.maxExactDeg());
        }
        return o;
    }

    /** {@code {"train": {metrics}, "validation": ..., "test": ...}}, non-empty splits only. */
    static ObjectNode json(Map<Split, ErrorReport> reports) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        reports.forEach((s, r) -> o.set(s.label(), ErrorReportJson.of(r)));
        return o;
    }
}
