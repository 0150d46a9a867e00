package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Locale;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.constraint.Correction;
import org.evojoint.correction.CorrectionComparison;
import org.evojoint.dataset.InputMode;
import org.evojoint.netfile.NetFile;
import org.evojoint.quaternion.Quaternion;

/** Text and JSON renderings of a {@link CorrectionComparison}. */
final class CorrectReport {

    private CorrectReport() {
    }

    static void print(PrintWriter w, String title, NetFile nf, CorrectionComparison c, Quaternion given) {
        Correction e = c.exact();
        w.printf(Locale.ROOT, "%s%n  target %s%s, input mode %s, limb %s, %s%n", title, c.target().label(),
                DatasetCommand.hemisphereNote(nf.targetHemisphere()), c.inputMode().label(), nf.limbAxis(),
                nf.joint().constraint());
        // one quaternion per line: side by side they would not fit a terminal
        w.printf(Locale.ROOT, "  %-22s %s%s%n", "input (w, x, y, z)", q(c.input()),
                c.input().equals(given) ? "" : " (normalised)");
        if (c.inputMode() == InputMode.SWING) {
            w.printf(Locale.ROOT, "  %-22s %s%n", "network input (swing)", q(c.netInput()));
        } else if (c.inputMode() == InputMode.DIRECTION) {
            w.printf(Locale.ROOT, "  %-22s %s%n", "swing", q(c.netInput()));
            w.printf(Locale.ROOT, "  %-22s %s%n", "network input (limb)", q(c.fed(nf.limbAxis())));
        }
        w.printf(Locale.ROOT, "  %-22s %s%n", "network output (raw)", q(c.output()));
        w.printf(Locale.ROOT, "  %-22s %s%n", "correction, network", q(c.netCorrection()));
        w.printf(Locale.ROOT, "  %-22s %s%n", "correction, exact", q(e.correction()));
        w.printf(Locale.ROOT, "  %-22s %s%n", "corrected, network", q(c.netCorrected()));
        w.printf(Locale.ROOT, "  %-22s %s%n", "corrected, exact", q(e.corrected()));
        w.printf(Locale.ROOT, "  angle between the network-corrected and the exact corrected orientation: %.6f deg%n",
                c.angleDeg());
        w.printf(Locale.ROOT, "  endpoint distance (Pythagorean error, limb length 1): %.9f%n", c.endpointDistance());
        w.printf(Locale.ROOT, "  input valid: %s%n", e.valid() ? "yes"
                : String.format(Locale.ROOT, "no (the exact correction turns by %.6f deg%s)", Math.toDegrees(e.angle()),
                        e.unique() ? "" : "; the nearest boundary point is not unique, this is one of several"));
        w.printf(Locale.ROOT, "  network classifies it: %s (its correction turns by %.6f deg, threshold %s deg)%n",
                c.networkInvalid() ? "invalid" : "valid", c.turnDeg(), EvalReport.plain(c.thresholdDeg()));
    }

    private static String q(Quaternion q) {
        return String.format(Locale.ROOT, "(%+.8f, %+.8f, %+.8f, %+.8f)", q.w(), q.x(), q.y(), q.z());
    }

    static ObjectNode json(CorrectionComparison c, Quaternion given, NetFile nf) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.set("given", array(given));
        o.set("input", array(c.input()));
        o.put("target", c.target().label());
        o.put("inputMode", c.inputMode().label());
        o.set("networkInput", array(c.fed(nf.limbAxis())));
        if (c.inputMode() == InputMode.DIRECTION) {
            o.set("swing", array(c.netInput()));
        }
        o.set("output", array(c.output()));
        ObjectNode net = o.putObject("network");
        net.set("correction", array(c.netCorrection()));
        net.set("corrected", array(c.netCorrected()));
        Correction e = c.exact();
        ObjectNode exact = o.putObject("exact");
        exact.set("correction", array(e.correction()));
        exact.set("corrected", array(e.corrected()));
        exact.put("turnDeg", Math.toDegrees(e.angle()));
        exact.put("unique", e.unique());
        o.put("angleDeg", c.angleDeg());
        o.put("endpointDistance", c.endpointDistance());
        o.put("valid", e.valid());
        o.put("networkInvalid", c.networkInvalid());
        o.put("networkTurnDeg", c.turnDeg());
        o.put("thresholdDeg", c.thresholdDeg());
        return o;
    }

    private static ArrayNode array(Quaternion q) {
        return JsonNodeFactory.instance.arrayNode().add(q.w()).add(q.x()).add(q.y()).add(q.z());
    }
}
