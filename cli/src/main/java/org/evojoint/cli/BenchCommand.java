package org.evojoint.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.constraint.Joint;
import org.evojoint.constraint.Limb;
import org.evojoint.dataset.Split;
import org.evojoint.evolution.EvolutionListener;
import org.evojoint.experiment.EvolutionResult;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.io.Json;
import org.evojoint.io.Labeled;
import org.evojoint.netfile.NetFile;
import org.evojoint.network.Activation;
import org.evojoint.network.Network;
import org.evojoint.network.Topology;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;
import org.evojoint.training.WeightInit;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code evojoint bench}: the project's performance figures, measured against the targets. */
@Command(name = "bench", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Measure (a) single-thread training throughput in CUPS on workload W1, (b) nanoseconds"
                + " per single correction query, network against the exact polygon correction for 8, 16, 32 and 64"
                + " vertices, and (c) the wall time of the Table I evolution on the regular 20-degree sample, all"
                + " cores.",
            "Targets: (a) >= 2.0e9 CUPS, (b) <= 200 ns per network query, (c) <= 60 s."})
final class BenchCommand implements Callable<Integer> {

    /** The parts {@code --only} selects, by label. */
    enum Part implements Labeled {
        TRAINING, QUERY, EVOLUTION;

        @Override
        public String label() {
            return name().toLowerCase(Locale.ROOT);
        }

        static List<String> labels() {
            return Labeled.labels(values());
        }
    }

    static final double CUPS_TARGET = 2.0e9, QUERY_TARGET_NS = 200, EVOLUTION_TARGET_S = 60;

    @Spec
    CommandSpec spec;

    @Option(names = "--only", split = ",", paramLabel = "PART",
            description = "Run only these parts: training, query, evolution (default: all).")
    List<String> only;

    @Option(names = "--repetitions", paramLabel = "N", defaultValue = "5",
            description = "Timed repetitions per measurement; the median is reported (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--net", paramLabel = "NET.json",
            description = "Network for the query benchmark (default: a layered 4-20-4 network and the full 4-20-4 GMLP).")
    Path net;

    @Option(names = "--json", description = "Print the results as JSON.")
    boolean json;

    @Override
    public Integer call() throws Exception {
        List<String> parts = only == null ? Part.labels() : only;
        for (String p : parts) {
            if (Labeled.fromLabel(Part.class, p) == null) {
                throw new CliException(ExitCodes.USAGE, "--only takes " + String.join(", ", Part.labels())
                        + ", got '" + p + "'");
            }
        }
        if (repetitions < 1) {
            throw new CliException(ExitCodes.USAGE, "--repetitions must be at least 1");
        }
        PrintWriter out = spec.commandLine().getOut(), err = spec.commandLine().getErr();
        ObjectNode result = JsonNodeFactory.instance.objectNode();
        result.put("machine", Benchmarks.machine());
        if (!json) {
            out.println("machine: " + Benchmarks.machine());
        }
        if (parts.contains("training")) {
            progress(err, "training throughput (W1, one thread)...");
            double[] cups = Benchmarks.w1Cups(repetitions);
            ObjectNode o = result.putObject("training");
            o.put("cups", cups[0]);
            o.put("secondsPerRun", cups[1]);
            o.put("target", CUPS_TARGET);
            if (!json) {
                out.printf(Locale.ROOT, "(a) training, W1 (184 weights x 2000 patterns x 500 epochs, iRprop-, one thread):"
                        + " %.3f s, %.3g CUPS   target >= %.1e  %s%n", cups[1], cups[0], CUPS_TARGET,
                        verdict(cups[0] >= CUPS_TARGET));
            }
        }
        if (parts.contains("query")) {
            progress(err, "single correction queries...");
            query(out, result.putObject("query"));
        }
        if (parts.contains("evolution")) {
            progress(err, "Table I evolution on the regular 20-degree sample (50 generations x 20)...");
            evolution(out, result.putObject("evolution"));
        }
        if (json) {
            out.print(Json.write(result));
        }
        return ExitCodes.OK;
    }

    private void query(PrintWriter out, ObjectNode o) {
        double[][] qs = Benchmarks.queries(1024);
        var nets = o.putArray("networks");
        if (net != null) {
            queryNetwork(out, nets, net.toString(), NetFile.read(net).network(), qs);
        } else {
            queryNetwork(out, nets, "layered 4-20-4", layered(), qs);
            queryNetwork(out, nets, "full 4-20-4 GMLP (Table I genome, all links)", fullGmlp(), qs);
        }
        var exact = o.putObject("exactPolygonNanos");
        for (int n : new int[] {8, 16, 32, 64}) {
            Joint joint = new Joint(Limb.along(Vec3.Y), Benchmarks.polygon(n));
            double ns = Benchmarks.exactQueryNanos(joint, qs, repetitions);
            exact.put(Integer.toString(n), ns);
            if (!json) {
                out.printf(Locale.ROOT, "    exact polygon correction, %2d vertices: %.1f ns%n", n, ns);
            }
        }
    }

    private void queryNetwork(PrintWriter out, com.fasterxml.jackson.databind.node.ArrayNode nets, String name,
                              Network network, double[][] qs) {
        double ns = Benchmarks.networkQueryNanos(network, qs, repetitions);
        ObjectNode n = nets.addObject();
        n.put("network", name);
        n.put("hidden", network.topology().hiddenCount());
        n.put("links", network.topology().linkCount());
        n.put("nanos", ns);
        n.put("target", QUERY_TARGET_NS);
        if (!json) {
            out.printf(Locale.ROOT, "(b) network correction query, %s (%d hidden, %d links): %.1f ns   target <= %.0f ns  %s%n",
                    name, network.topology().hiddenCount(), network.topology().linkCount(), ns, QUERY_TARGET_NS,
                    verdict(ns <= QUERY_TARGET_NS));
        }
    }

    /** A layered 4-20-4 network: every hidden node one activation away from the inputs. */
    static Network layered() {
        Topology t = Topology.layered(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        return Network.of(t, WeightInit.initialize(t, WeightInit.UNIFORM, 0.3, Rng.seeded(5)));
    }

    private void evolution(PrintWriter out, ObjectNode o) throws IOException, InterruptedException {
        RunConfig rc = ConfigReader.parse(resource("samples/regular-cone-20.json"));
        Path dir = Files.createTempDirectory("evojoint-bench");
        try {
            long t0 = System.nanoTime();
            EvolutionResult result;
            try (EvolutionRun run = EvolutionRun.create(rc, dir, false)) {
                result = run.run(Runtime.getRuntime().availableProcessors(), EvolutionListener.NONE);
            }
            double seconds = (System.nanoTime() - t0) / 1e9;
            double pyth = result.metrics().get(Split.TEST).meanPythagorean();
            o.put("seconds", seconds);
            o.put("threads", Runtime.getRuntime().availableProcessors());
            o.put("testMeanPythagorean", pyth);
            o.put("target", EVOLUTION_TARGET_S);
            if (!json) {
                out.printf(Locale.ROOT, "(c) Table I evolution, regular 20-degree sample, %d threads: %.1f s   target <= %.0f s  %s"
                                + "   (best net's mean Pythagorean test error %.4f)%n",
                        Runtime.getRuntime().availableProcessors(), seconds, EVOLUTION_TARGET_S,
                        verdict(seconds <= EVOLUTION_TARGET_S), pyth);
            }
        } finally {
            deleteTree(dir);
        }
    }

    /** The largest network the Table I genome can express: every forward link among 4 + 20 + 4 nodes. */
    static Network fullGmlp() {
        Topology top = Topology.complete(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        return Network.of(top, WeightInit.initialize(top, WeightInit.UNIFORM, 0.3, Rng.seeded(5)));
    }

    private static String resource(String name) {
        try (InputStream in = BenchCommand.class.getResourceAsStream(name)) {
            if (in == null) {
                throw new IllegalStateException("missing bundled resource " + name);
            }
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        try (var s = Files.walk(dir)) {
            s.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        }
    }

    private void progress(PrintWriter err, String what) {
        if (!json) {
            err.println("measuring " + what);
            err.flush();
        }
    }

    private static String verdict(boolean met) {
        return met ? "[met]" : "[NOT met]";
    }
}
