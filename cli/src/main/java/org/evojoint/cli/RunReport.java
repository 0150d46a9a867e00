package org.evojoint.cli;

import java.io.PrintWriter;
import java.util.Iterator;
import java.util.Locale;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;

/** Prints the metrics block of a run summary (as written by the core's RunSummary) as a table. */
final class RunReport {

    private RunReport() {
    }

    static void metricsTable(PrintWriter w, JsonNode metrics) {
        w.printf(Locale.ROOT, "  %-10s %8s %11s %11s %10s %10s %9s %9s %7s %7s %7s %7s%n", "split", "patterns",
                "SSE", "MSE", "mean pyth", "max pyth", "mean deg", "max deg", "TP", "FP", "TN", "FN");
        for (Iterator<Map.Entry<String, JsonNode>> it = metrics.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            JsonNode m = e.getValue(), c = m.get("confusion");
            w.printf(Locale.ROOT, "  %-10s %8d %11.5g %11.4e %10.5f %10.5f %9.4f %9.3f %7d %7d %7d %7d%n", e.getKey(),
                    m.get("patterns").asInt(), m.get("sse").asDouble(), m.get("mse").asDouble(),
                    m.get("meanPythagorean").asDouble(), m.get("maxPythagorean").asDouble(),
                    m.get("meanAngularDeg").asDouble(), m.get("maxAngularDeg").asDouble(),
                    c.get("truePositive").asLong(), c.get("falsePositive").asLong(), c.get("trueNegative").asLong(),
                    c.get("falseNegative").asLong());
        }
    }
}
