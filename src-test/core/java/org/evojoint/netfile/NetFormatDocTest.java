package org.evojoint.netfile;

import org.evojoint.io.Json;
import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.dataset.InputMode;
import org.evojoint.dataset.TargetHemisphere;
import org.evojoint.dataset.TargetKind;
import org.evojoint.metrics.DeadZone;
import org.evojoint.network.Network;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * docs/net-format.md is right: its example loads and gives the outputs it lists, and its Python evaluator agrees
 * with evojoint bit for bit on random networks with every kind of link, folded gains, and nodes listed in other
 * topological orders. The Python part needs {@code python3} and is skipped without it.
 */
class NetFormatDocTest {

    @TempDir
    static Path dir;

    static String doc;

    @BeforeAll
    static void readTheDocument() throws IOException {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            Path d = p.resolve("docs").resolve("net-format.md");
            if (Files.exists(d) && Files.exists(p.resolve("pom.xml"))) {
                doc = Files.readString(d);
                return;
            }
        }
        throw new IllegalStateException("no docs/net-format.md above " + Path.of("").toAbsolutePath());
    }

    /** The first code block in {@code language} that contains {@code marker}. */
    private static String block(String language, String marker) {
        Matcher m = Pattern.compile("```" + language + "\\n(.*?)```", Pattern.DOTALL).matcher(doc);
        while (m.find()) {
            if (m.group(1).contains(marker)) {
                return m.group(1);
            }
        }
        throw new AssertionError("no ```" + language + " block containing " + marker + " in net-format.md");
    }

    private static String example() {
        return block("json", "\"provenance\": {\"createdBy\"");
    }

    /** The example's input and its listed outputs, from the text after the example. */
    private static double[][] exampleCase() {
        Matcher q = Pattern.compile("For `q = \\(([^)]*)\\)`").matcher(doc);
        Matcher out = Pattern.compile("(?m)^    (\\S+ \\S+ \\S+ \\S+)$").matcher(doc);
        assertThat(q.find() && out.find()).isTrue();
        return new double[][] {numbers(q.group(1).split(",\\s*")), numbers(out.group(1).split(" "))};
    }

    private static double[] numbers(String[] s) {
        double[] d = new double[s.length];
        for (int i = 0; i < s.length; i++) {
            d[i] = Double.parseDouble(s[i]);
        }
        return d;
    }

    @Test
    void theExampleLoadsAndGivesTheListedOutputs() throws Exception {
        Path f = Files.writeString(dir.resolve("example.json"), example());
        double[][] c = exampleCase();

        NetFile net = NetFile.read(f);
        double[] out = new double[4];
        net.network().newQuery().evaluate(c[0], 0, out, 0);

        assertThat(net.network().topology().hiddenCount()).isEqualTo(1);
        assertThat(out).containsExactly(c[1]);
    }

    @Test
    void thePythonEvaluatorAgreesBitForBit() throws Exception {
        assumeTrue(python3Available(), "python3 is not installed");
        Path script = Files.writeString(dir.resolve("evojoint_net.py"), block("python", "def evaluate"));
        SplittableRandom rnd = new SplittableRandom(2026);
        List<ObjectNode> docs = new ArrayList<>();
        docs.add((ObjectNode) Json.parse(example()));
        docs.add(RandomNets.file(RandomNets.everyFeature(rnd), rnd).toJson());
        for (int k = 0; k < 12; k++) {
            Network net = RandomNets.network(rnd, rnd.nextInt(9), rnd.nextDouble(0.2, 0.9), k % 3 == 0 ? 30 : 2, true);
            ObjectNode written = RandomNets.file(net, rnd).toJson();
            docs.add(written);
            docs.add(RandomNets.shuffleLinks(RandomNets.interleaveInputs(written, rnd), rnd));
            docs.add(RandomNets.anyTopologicalOrder(written, rnd));
        }
        int n = 300;
        double[][] in = RandomNets.inputs(rnd, n);
        int zoned = docs.size();
        for (int d = 1; d < zoned; d += 3) { // dead zones from the 30th to the 70th percentile of a net's turns
            NetFile nf = NetFile.fromJson(docs.get(d), Path.of("net.json"));
            org.evojoint.correction.CorrectionComparison[] c = new org.evojoint.correction.CorrectionComparison[n];
            new org.evojoint.correction.NetworkCorrector(nf).compare(in, n, c);
            double[] turns = java.util.Arrays.stream(c).mapToDouble(x -> x.turnDeg()).toArray();
            docs.add(nf.withDeadZone(new DeadZone(DeadZone.percentile(turns, 30), DeadZone.percentile(turns, 70)))
                    .toJson());
        }
        int endpoints = docs.size();
        for (int d = 1; d < zoned; d += 2) { // the same networks with target endpoint, every third with a dead zone
            NetFile nf = NetFile.fromJson(docs.get(d), Path.of("net.json"));
            NetFile ep = new NetFile(nf.network(), TargetKind.ENDPOINT, TargetHemisphere.INPUT, nf.inputMode(),
                    nf.limbAxis(), nf.constraint(), nf.provenance());
            if (d % 3 == 1) {
                org.evojoint.correction.CorrectionComparison[] c = new org.evojoint.correction.CorrectionComparison[n];
                new org.evojoint.correction.NetworkCorrector(ep).compare(in, n, c);
                double[] turns = java.util.Arrays.stream(c).mapToDouble(x -> x.turnDeg()).toArray();
                ep = ep.withDeadZone(new DeadZone(DeadZone.percentile(turns, 30), DeadZone.percentile(turns, 70)));
            }
            docs.add(ep.toJson());
        }
        List<Path> files = new ArrayList<>();
        for (int d = 0; d < docs.size(); d++) {
            files.add(Files.writeString(dir.resolve("net" + d + ".json"), Json.write(docs.get(d))));
        }
        List<double[][]> python = python(script, files, in);
        int compared = 0, swingNets = 0, directionNets = 0;
        double maxDiff = 0, zonedDiff = 0;
        for (int d = 0; d < docs.size(); d++) {
            NetFile nf = NetFile.read(files.get(d));
            swingNets += nf.inputMode() == InputMode.SWING ? 1 : 0;
            directionNets += nf.inputMode() == InputMode.DIRECTION ? 1 : 0;
            double[][] ref = new double[4][n];
            nf.inputMode().netInputs(in, n, nf.limbAxis(), ref);
            double[][] java = new double[8][];
            System.arraycopy(nf.network().forward(nf.inputMode().encode(ref, n, nf.limbAxis()), n), 0, java, 0, 4);
            double[][] corrected = new double[4][n];
            new org.evojoint.correction.NetworkCorrector(nf).correct(in, n, corrected);
            System.arraycopy(corrected, 0, java, 4, 4);
            for (int c = 0; c < 8 && d < zoned; c++) {
                for (int i = 0; i < n; i++) {
                    maxDiff = Math.max(maxDiff, Math.abs(java[c][i] - python.get(d)[c][i]));
                    compared++;
                }
            }
            if (d >= zoned) {
                // the dead zone's and the endpoint target's sin, cos and atan2 are the platform's: the outputs
                // agree bit for bit, the corrected orientations to rounding
                for (int c = 0; c < 8; c++) {
                    double[] p = python.get(d)[c];
                    if (c < 4) {
                        assertThat(p).as("net %d: raw output %d", d, c).isEqualTo(java[c]);
                    } else {
                        for (int i = 0; i < n; i++) {
                            zonedDiff = Math.max(zonedDiff, Math.abs(java[c][i] - p[i]));
                        }
                    }
                }
                assertThat(zonedDiff).as("net %d (dead zone or endpoint): Python and Java corrected orientations",
                        d).isLessThan(5e-13);
                continue;
            }
            assertThat(python.get(d)).as("net %d (%s mode): Python and Java raw outputs and corrected orientations"
                    + " (largest difference so far %s)", d, nf.inputMode().label(), maxDiff).isEqualTo(java);
        }
        assertThat(endpoints - zoned).as("nets with a dead zone").isGreaterThanOrEqualTo(10);
        assertThat(docs.size() - endpoints).as("endpoint nets").isGreaterThanOrEqualTo(15);
        assertThat(swingNets).as("nets in swing mode among %d", docs.size()).isBetween(3, docs.size() - 3);
        assertThat(directionNets).as("nets in direction mode among %d", docs.size()).isBetween(3, docs.size() - 3);
        System.out.printf("net-format.md Python evaluator: %d outputs and corrections of %d nets (%d in swing mode),"
                + " largest difference %s; %d more with a dead zone or target endpoint, corrected to %s%n", compared,
                zoned, swingNets, maxDiff, docs.size() - zoned, zonedDiff);
    }

    @Test
    void thePythonScriptRunsAsDocumented() throws Exception {
        assumeTrue(python3Available(), "python3 is not installed");
        Path script = Files.writeString(dir.resolve("evojoint_net.py"), block("python", "def evaluate"));
        Path net = Files.writeString(dir.resolve("example.json"), example());
        double[][] c = exampleCase();

        String out = run(List.of("python3", script.toString(), net.toString()),
                c[0][0] + " " + c[0][1] + " " + c[0][2] + " " + c[0][3] + "\n");

        assertThat(numbers(out.strip().split(" "))).containsExactly(c[1]);
    }

    private static boolean python3Available() {
        try {
            Process p = new ProcessBuilder("python3", "--version").redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            return p.waitFor(30, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return false;
        }
    }

    /**
     * Evaluates every net with the documented {@code load}, {@code evaluate} and {@code correct}, in one Python
     * process (starting one per net would take most of the test's time); per net, component-major, the four raw
     * outputs then the four components of the corrected orientation.
     */
    private static List<double[][]> python(Path script, List<Path> nets, double[][] in) throws Exception {
        int n = in[0].length;
        StringBuilder lines = new StringBuilder();
        for (int i = 0; i < n; i++) {
            lines.append(in[0][i]).append(' ').append(in[1][i]).append(' ').append(in[2][i]).append(' ')
                    .append(in[3][i]).append('\n');
        }
        String driver = String.join("\n",
                "import sys",
                "sys.path.insert(0, sys.argv[1])",
                "import evojoint_net",
                "qs = [[float(c) for c in l.split()] for l in sys.stdin if l.strip()]",
                "for path in sys.argv[2:]:",
                "    net = evojoint_net.load(path)",
                "    for q in qs:",
                "        print(' '.join(repr(v) for v in evojoint_net.evaluate(net, q) + evojoint_net.correct(net, q)))",
                "");
        List<String> command = new ArrayList<>(List.of("python3", "-c", driver, script.getParent().toString()));
        nets.forEach(p -> command.add(p.toString()));
        List<String> rows = run(command, lines.toString()).lines().toList();
        assertThat(rows).hasSize(n * nets.size());
        List<double[][]> out = new ArrayList<>();
        for (int d = 0; d < nets.size(); d++) {
            double[][] o = new double[8][n];
            for (int i = 0; i < n; i++) {
                double[] v = numbers(rows.get(d * n + i).split(" "));
                for (int c = 0; c < 8; c++) {
                    o[c][i] = v[c];
                }
            }
            out.add(o);
        }
        return out;
    }

    /** Runs {@code command} with {@code input} on stdin; its stdout. */
    private static String run(List<String> command, String input) throws Exception {
        Path in = Files.writeString(dir.resolve("stdin.txt"), input);
        Process p = new ProcessBuilder(command).redirectInput(in.toFile())
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        String text = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).isTrue();
        assertThat(p.exitValue()).as("exit code of %s", command.get(0)).isZero();
        return text;
    }
}
