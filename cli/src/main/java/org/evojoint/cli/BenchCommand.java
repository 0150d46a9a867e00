package org.evojoint.cli;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.ConstraintConfig;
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
        description = {"Measure (a) single-thread training throughput in CUPS on workload W1; (b) batch corrections "
            + "per second on one core, the network (batch kernel over tiles, then normalise and apply each output) "
            + "against the exact correction of its constraint on the same orientations, uniform random rotations and "
            + "swings; (c) single-query latency of the network, the full 4-20-4 GMLP and a layered 4-20-4 against the "
            + "exact correction (and, for reference, exact corrections of star polygons of 8, 32 and 64 vertices); "
            + "and (d) the wall time of the Table I evolution on the regular 20-degree sample, all cores, in the "
            + "paper's profile (samples/paper/table3-regular.json, the target's) and in evojoint's (the sample as "
            + "bundled: its nets have up to 30 hidden nodes, no target). The network is the bundled irregular "
            + "sample's unless --net names another.",
            "Targets: (a) >= 2.0e9 CUPS; (b) >= 1e7 network corrections/s and >= 4 times the exact correction's "
            + "rate; (c) a GMLP query no slower than the exact correction, the layered one at most half of it; "
            + "(d) <= 60 s in the paper's profile. Ratios come from one run, side by side: compare them rather "
            + "than absolute figures across runs."})
final class BenchCommand implements Callable<Integer> {

    /** The parts {@code --only} selects, by label. */
    enum Part implements Labeled {
        TRAINING, BATCH, QUERY, EVOLUTION;

        @Override
        public String label() {
            return name().toLowerCase(Locale.ROOT);
        }

        static List<String> labels() {
            return Labeled.labels(values());
        }
    }

    static final double CUPS_TARGET = 2.0e9, EVOLUTION_TARGET_S = 60;
    /** Batch targets: network corrections per second, and their ratio to the exact correction's. */
    static final double BATCH_TARGET_PER_S = 1e7, BATCH_TARGET_RATIO = 4;
    /** Latency targets, as ratios to the exact correction's: a GMLP query, and a layered network's. */
    static final double GMLP_TARGET_RATIO = 1, LAYERED_TARGET_RATIO = 0.5;
    /**
     * The evolution part's configurations: the regular sample in the paper's profile (Table I, which the target
     * was set for) and as bundled, in evojoint's profile (the same budget; larger networks).
     */
    static final String PAPER_REGULAR = "samples/paper/table3-regular.json", REGULAR = "samples/regular-cone-20.json";
    /** The default network: the irregular sample's, bundled with the tool. */
    static final String SAMPLE_NET = "samples/nets/irregular-shoulder.net.json";

    @Spec
    CommandSpec spec;

    @Option(names = "--only", split = ",", paramLabel = "PART",
            description = "Run only these parts: training, batch, query, evolution (default: all).")
    List<String> only;

    @Option(names = "--repetitions", paramLabel = "N", defaultValue = "5",
            description = "Timed repetitions per measurement; the median is reported (default: ${DEFAULT-VALUE}).")
    int repetitions;

    @Option(names = "--net", paramLabel = "NET.json",
            description = "Net file for the batch and query benchmarks, compared with the exact correction of its "
                    + "constraint (default: the irregular sample's net, " + SAMPLE_NET + ").")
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
        NetFile subject = parts.contains("batch") || parts.contains("query") ? subject() : null;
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
        if (parts.contains("batch")) {
            progress(err, "batch corrections, network against exact, one thread...");
            batch(out, result.putObject("batch"), subject);
        }
        if (parts.contains("query")) {
            progress(err, "single correction queries...");
            query(out, result.putObject("query"), subject);
        }
        if (parts.contains("evolution")) {
            progress(err, "Table I evolution on the regular 20-degree sample (50 generations x 20), paper profile...");
            ObjectNode paper = result.putObject("evolution");
            evolution(out, paper, PAPER_REGULAR, "paper profile", true);
            progress(err, "the same sample in evojoint's profile...");
            evolution(out, paper.putObject("evojointProfile"), REGULAR, "evojoint profile", false);
        }
        if (json) {
            out.print(Json.write(result));
        }
        return ExitCodes.OK;
    }

    /** The net under test: --net, or the bundled sample. */
    private NetFile subject() {
        if (net != null) {
            return NetFile.read(net);
        }
        try {
            return NetFile.fromJson(Json.parse(resource(SAMPLE_NET)), Path.of(SAMPLE_NET));
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException("the bundled " + SAMPLE_NET + " is not JSON: " + Json.describe(e), e);
        }
    }

    private String subjectName() {
        return net != null ? net.toString() : SAMPLE_NET;
    }

    private static String describe(ConstraintConfig c) {
        return c instanceof ConstraintConfig.Polygon p ? p.vertices().size() + "-vertex polygon" : "cone";
    }

    private void batch(PrintWriter out, ObjectNode o, NetFile subject) {
        Network network = subject.network();
        Joint joint = subject.joint();
        o.put("network", subjectName());
        o.put("constraint", describe(subject.constraint()));
        o.put("orientationsPerBatch", Benchmarks.BATCH);
        o.put("targetPerSecond", BATCH_TARGET_PER_S);
        o.put("targetRatio", BATCH_TARGET_RATIO);
        if (!json) {
            out.printf(Locale.ROOT, "(b) batch corrections of %d orientations, one thread: %s (%d hidden, %d links)"
                    + " against the exact %s correction%n", Benchmarks.BATCH, subjectName(),
                    network.topology().hiddenCount(), network.topology().linkCount(), describe(subject.constraint()));
        }
        for (boolean twist : new boolean[] {true, false}) {
            double[][] qs = Benchmarks.orientations(Benchmarks.BATCH, twist, subject.limbAxis());
            // side by side: network, exact, network again, and the network's figure the geometric mean of its two, so
            // that a drift of the machine's pace during the three affects the ratio least
            double netA = Benchmarks.networkBatchPerSecond(subject, qs, repetitions);
            double exact = Benchmarks.exactBatchPerSecond(joint, qs, repetitions);
            double netB = Benchmarks.networkBatchPerSecond(subject, qs, repetitions);
            double perSecond = Math.sqrt(netA * netB), ratio = perSecond / exact;
            String kind = twist ? "uniform rotations (with twist)" : "swings";
            ObjectNode k = o.putObject(twist ? "uniform" : "swings");
            k.put("networkPerSecond", perSecond);
            k.put("exactPerSecond", exact);
            k.put("ratio", ratio);
            if (!json) {
                out.printf(Locale.ROOT, "    %-30s network %.3g/s (%.1f ns each), exact %.3g/s (%.1f ns): %.2f times"
                                + "   target >= %.0e/s and >= %.0f times  %s%n", kind, perSecond, 1e9 / perSecond,
                        exact, 1e9 / exact, ratio, BATCH_TARGET_PER_S, BATCH_TARGET_RATIO,
                        verdict(perSecond >= BATCH_TARGET_PER_S && ratio >= BATCH_TARGET_RATIO));
            }
        }
    }

    private void query(PrintWriter out, ObjectNode o, NetFile subject) {
        double[][] qs = Benchmarks.queries(1024, subject.limbAxis());
        double exact = Benchmarks.exactQueryNanos(subject.joint(), qs, repetitions);
        o.put("exactNanos", exact);
        o.put("constraint", describe(subject.constraint()));
        if (!json) {
            out.printf(Locale.ROOT, "(c) single correction query, swings: exact %s correction (%s): %.1f ns%n",
                    describe(subject.constraint()), subjectName(), exact);
        }
        var nets = o.putArray("networks");
        queryNetwork(out, nets, subjectName(), subject.network(), qs, exact, GMLP_TARGET_RATIO);
        queryNetwork(out, nets, "full 4-20-4 GMLP (Table I genome, all links)", fullGmlp(), qs, exact,
                GMLP_TARGET_RATIO);
        queryNetwork(out, nets, "layered 4-20-4", layered(), qs, exact, LAYERED_TARGET_RATIO);
        var sweep = o.putObject("exactStarPolygonNanos");
        StringBuilder line = new StringBuilder("    for reference, exact corrections of star polygons:");
        for (int n : new int[] {8, 32, 64}) {
            Joint joint = new Joint(Limb.along(Vec3.Y), Benchmarks.polygon(n));
            double ns = Benchmarks.exactQueryNanos(joint, Benchmarks.queries(1024, Vec3.Y), repetitions);
            sweep.put(Integer.toString(n), ns);
            line.append(String.format(Locale.ROOT, " %d vertices %.1f ns,", n, ns));
        }
        if (!json) {
            out.println(line.substring(0, line.length() - 1));
        }
    }

    private void queryNetwork(PrintWriter out, com.fasterxml.jackson.databind.node.ArrayNode nets, String name,
                              Network network, double[][] qs, double exactNanos, double targetRatio) {
        double ns = Benchmarks.networkQueryNanos(network, qs, repetitions);
        ObjectNode n = nets.addObject();
        n.put("network", name);
        n.put("hidden", network.topology().hiddenCount());
        n.put("links", network.topology().linkCount());
        n.put("nanos", ns);
        n.put("ratio", ns / exactNanos);
        n.put("targetRatio", targetRatio);
        if (!json) {
            out.printf(Locale.ROOT, "    network %s (%d hidden, %d links): %.1f ns, %.2f of the exact   target <= %.1f"
                            + "  %s%n", name, network.topology().hiddenCount(), network.topology().linkCount(), ns,
                    ns / exactNanos, targetRatio, verdict(ns <= targetRatio * exactNanos));
        }
    }

    /** A layered 4-20-4 network: every hidden node one activation away from the inputs. */
    static Network layered() {
        Topology t = Topology.layered(4, 20, 4, Activation.LOGISTIC, Activation.IDENTITY);
        return Network.of(t, WeightInit.initialize(t, WeightInit.UNIFORM, 0.3, Rng.seeded(5)));
    }

    /**
     * Evolves the bundled configuration {@code sample} on all cores and reports its wall time into {@code o} (and,
     * unless JSON, as line (d), against the target when {@code targeted}).
     */
    private void evolution(PrintWriter out, ObjectNode o, String sample, String profile, boolean targeted)
            throws IOException, InterruptedException {
        RunConfig rc = ConfigReader.parse(resource(sample));
        Path dir = Files.createTempDirectory("evojoint-bench");
        try {
            long t0 = System.nanoTime();
            EvolutionResult result;
            try (EvolutionRun run = EvolutionRun.create(rc, dir, false)) {
                result = run.run(Runtime.getRuntime().availableProcessors(), EvolutionListener.NONE);
            }
            double seconds = (System.nanoTime() - t0) / 1e9;
            double pyth = result.metrics().get(Split.TEST).meanPythagorean();
            o.put("config", sample);
            o.put("seconds", seconds);
            o.put("threads", Runtime.getRuntime().availableProcessors());
            o.put("testMeanPythagorean", pyth);
            o.put("hidden", result.hidden());
            o.put("links", result.links());
            if (targeted) {
                o.put("target", EVOLUTION_TARGET_S);
            }
            if (!json) {
                String verdict = targeted ? String.format(Locale.ROOT, "   target <= %.0f s  %s", EVOLUTION_TARGET_S,
                        verdict(seconds <= EVOLUTION_TARGET_S)) : "   (no target)";
                out.printf(Locale.ROOT, "(d) Table I evolution, regular 20-degree sample, %s, %d threads: %.1f s%s"
                                + "   (best net: %d hidden nodes, %d links, mean Pythagorean test error %.4f)%n",
                        profile, Runtime.getRuntime().availableProcessors(), seconds, verdict, result.hidden(),
                        result.links(), pyth);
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

    static String resource(String name) {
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
