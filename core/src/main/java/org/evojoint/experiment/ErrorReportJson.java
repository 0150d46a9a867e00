package org.evojoint.experiment;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.metrics.ErrorReport;

/**
 * The JSON rendering of an {@link ErrorReport}, as summaries, net provenance and the CLI's {@code --json} outputs
 * print it: {@code patterns, sse, mse, meanPythagorean, maxPythagorean, meanAngularDeg, maxAngularDeg,
 * meanPythagoreanRaw, maxPythagoreanRaw, meanDistance4d, maxDistance4d, meanDistance4dRaw, maxDistance4dRaw,
 * thresholdDeg} and a {@code confusion} object.
 */
public final class ErrorReportJson {

    private ErrorReportJson() {
    }

    public static ObjectNode of(ErrorReport r) {
        ObjectNode o = JsonNodeFactory.instance.objectNode();
        o.put("patterns", r.patterns());
        o.put("sse", r.sse());
        o.put("mse", r.mse());
        o.put("meanPythagorean", r.meanPythagorean());
        o.put("maxPythagorean", r.maxPythagorean());
        o.put("meanAngularDeg", r.meanAngularDeg());
        o.put("maxAngularDeg", r.maxAngularDeg());
        o.put("meanPythagoreanRaw", r.meanPythagoreanRaw());
        o.put("maxPythagoreanRaw", r.maxPythagoreanRaw());
        o.put("meanDistance4d", r.meanDistance4d());
        o.put("maxDistance4d", r.maxDistance4d());
        o.put("meanDistance4dRaw", r.meanDistance4dRaw());
        o.put("maxDistance4dRaw", r.maxDistance4dRaw());
        o.put("thresholdDeg", r.thresholdDeg());
        ObjectNode c = o.putObject("confusion");
        c.put("truePositive", r.confusion().truePositive());
        c.put("falsePositive", r.confusion().falsePositive());
        c.put("trueNegative", r.confusion().trueNegative());
        c.put("falseNegative", r.confusion().falseNegative());
        c.put("accuracy", r.confusion().accuracy());
        return o;
    }
}
