package org.evojoint.training;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.evojoint.dataset.PatternSet;
import org.evojoint.network.Activation;
import org.evojoint.network.Topology;

/**
 * The reference case written by {@code src-test/core/resources/reference/rprop_reference.py}, an independent
 * plain-Python RPROP: a 4-3-4 network (logistic hidden, identity outputs), its initial weights, 20 patterns and
 * the SSE trajectory of every variant for two initial steps.
 */
final class RpropReference {

    static final double ETA_PLUS = 1.2, ETA_MINUS = 0.5, MIN_STEP = 1e-6, MAX_STEP = 50;
    static final int EPOCHS = 60;

    final Topology topology = Topology.layered(4, 3, 4, Activation.LOGISTIC, Activation.IDENTITY);
    final double[] initial = new double[topology.parameterCount()];
    final PatternSet patterns;
    /** Trajectories by "variant label @ initial step". */
    final Map<String, double[]> trajectories = new LinkedHashMap<>();

    private RpropReference(List<String> lines) {
        List<double[]> pats = new ArrayList<>();
        int assigned = 0;
        for (String line : lines) {
            if (line.isBlank() || line.startsWith("#")) {
                continue;
            }
            String[] f = line.trim().split(" ");
            switch (f[0]) {
                case "pattern": {
                    double[] v = new double[8];
                    for (int i = 0; i < 8; i++) {
                        v[i] = Double.parseDouble(f[1 + i]);
                    }
                    pats.add(v);
                    break;
                }
                case "weight": {
                    int l = topology.linkIndex(Integer.parseInt(f[1]), Integer.parseInt(f[2]));
                    if (l < 0) {
                        throw new IllegalStateException("no link " + f[1] + " -> " + f[2]);
                    }
                    initial[l] = Double.parseDouble(f[3]);
                    assigned++;
                    break;
                }
                case "bias":
                    initial[topology.biasIndex(Integer.parseInt(f[1]))] = Double.parseDouble(f[2]);
                    assigned++;
                    break;
                case "trajectory": {
                    double[] t = new double[f.length - 3];
                    for (int i = 0; i < t.length; i++) {
                        t[i] = Double.parseDouble(f[3 + i]);
                    }
                    trajectories.put(key(RpropVariant.fromLabel(f[1]), Double.parseDouble(f[2])), t);
                    break;
                }
                default:
                    throw new IllegalStateException("unexpected line: " + line);
            }
        }
        if (assigned != initial.length) {
            throw new IllegalStateException("the reference sets " + assigned + " of " + initial.length + " parameters");
        }
        double[][] in = new double[4][pats.size()], out = new double[4][pats.size()];
        for (int p = 0; p < pats.size(); p++) {
            for (int c = 0; c < 4; c++) {
                in[c][p] = pats.get(p)[c];
                out[c][p] = pats.get(p)[4 + c];
            }
        }
        patterns = PatternSet.of(in, out, new boolean[pats.size()]);
    }

    static String key(RpropVariant v, double initialStep) {
        return v.label() + " @ " + initialStep;
    }

    static RpropSettings settings(RpropVariant v, double initialStep) {
        return new RpropSettings(v, ETA_PLUS, ETA_MINUS, initialStep, MIN_STEP, MAX_STEP);
    }

    double[] trajectory(RpropVariant v, double initialStep) {
        double[] t = trajectories.get(key(v, initialStep));
        if (t == null) {
            throw new IllegalStateException("no reference for " + key(v, initialStep));
        }
        return t;
    }

    static RpropReference load() {
        try (InputStream s = RpropReference.class.getResourceAsStream("/reference/rprop-reference.txt")) {
            if (s == null) {
                throw new IllegalStateException("reference/rprop-reference.txt is not on the test class path");
            }
            BufferedReader r = new BufferedReader(new InputStreamReader(s, StandardCharsets.UTF_8));
            List<String> lines = new ArrayList<>();
            for (String line = r.readLine(); line != null; line = r.readLine()) {
                lines.add(line);
            }
            return new RpropReference(lines);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
