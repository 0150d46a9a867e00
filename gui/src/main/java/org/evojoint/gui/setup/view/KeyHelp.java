package org.evojoint.gui.setup.view;

import static java.util.Map.entry;

import java.util.Map;
import java.util.Set;

/**
 * What each configuration key means, as docs/configuration.md and docs/evolution.md's key tables say it: the
 * setup form's tooltips. The cone's and the polygon's keys are told apart as {@code constraint.cone.center} and
 * {@code constraint.polygon.center}; their file key (and the key of their messages) is {@code constraint.center}.
 */
public final class KeyHelp {

    /** One row of a key table. */
    public record Help(String type, String defaultValue, String meaning) {
    }

    private static final Map<String, Help> HELP = Map.ofEntries(
        entry("name", new Help("string", "\"\"", "a label for reports")),
        entry("description", new Help("string", "\"\"", "free text")),
        entry("limb.axis", new Help("direction", "\"Y\"",
                "the rest direction a of the limb (the paper's \"limb start alignment\")")),
        entry("constraint.type", new Help("\"cone\" or \"polygon\"", "required", "the shape")),
        entry("constraint.cone.center", new Help("direction", "the limb axis", "the cone's axis")),
        entry("constraint.cone.radiusDeg", new Help("number, degrees, in (0, 180)", "required",
                "the cone's half-angle")),
        entry("constraint.polygon.center", new Help("direction", "required",
                "a direction inside the valid region; picks which side of the boundary is valid")),
        entry("constraint.polygon.vertices", new Help("array of directions, at least 3", "required",
                "the boundary in order, joined by minor great-circle arcs; simple, possibly concave")),
        entry("dataset.sampler", new Help("\"swing\", \"swing-twist\", \"uniform\", \"paper\"", "\"swing\"",
                "how orientations are drawn (datasets.md); paper is evojoint's construction of the paper's datasets"
                        + " (paper-datasets.md)")),
        entry("dataset.twistRangeDeg", new Help("[min, max], degrees, -180 ≤ min ≤ max ≤ 180", "[-180, 180]",
                "twist range; only with swing-twist")),
        entry("dataset.swingSpan", new Help("number in (0, 8]", "2",
                "the paper sampler's largest swing as a multiple of the constraint's extent (cone radius, or a"
                        + " polygon's farthest vertex), capped at 360°; only with paper")),
        entry("dataset.train", new Help("integer in [1, 10⁷]", "1000", "training patterns")),
        entry("dataset.validation", new Help("integer in [0, 10⁷]", "500",
                "validation patterns (fitness during evolution)")),
        entry("dataset.test", new Help("integer in [0, 10⁷]", "1000", "test patterns (reporting)")),
        entry("dataset.hemisphere", new Help("\"as-sampled\", \"canonical\", \"both\"", "\"as-sampled\"",
                "input sign: as drawn (with paper: the paper's AMB), w ≥ 0 (with paper: non-AMB), random sign"
                        + " (evojoint's own experiment)")),
        entry("dataset.target", new Help("\"correction\", \"corrected\", \"endpoint\"", "\"endpoint\"",
                "what the network outputs: k, k q, or the nearest valid limb direction b as (0, b) (datasets.md)")),
        entry("dataset.targetHemisphere", new Help("\"input\", \"canonical\"", "\"input\"",
                "which of the two quaternions q', -q' of the corrected orientation the target stands for: the one"
                        + " on the input's side (k, or k q), or the one with w ≥ 0 whatever the input's side (the"
                        + " paper's one-sheet fix, paper-datasets.md); written to configurations and nets only when"
                        + " canonical; only input with target endpoint (datasets.md)")),
        entry("dataset.invalidShare", new Help("number in [0, 1] or null", "null",
                "when set, the exact share of invalid patterns in every split")),
        entry("dataset.boundaryShare", new Help("number in [0, 1] or null", "null",
                "when set, the exact share of the training split's patterns whose limb endpoint lies within"
                        + " boundaryBandDeg of the boundary, on either side; validation and test as sampled; not with"
                        + " invalidShare (datasets.md)")),
        entry("dataset.boundaryBandDeg", new Help("number, degrees, in (0, 90]", "10",
                "the band of boundaryShare; only with boundaryShare")),
        entry("dataset.seed", new Help("integer (64-bit)", "1", "the dataset's random seed")),
        entry("dataset.inputMode", new Help("\"swing\", \"quaternion\", \"direction\"", "\"direction\"",
                "what the networks are fed for an orientation q: its swing about the limb axis, q itself (the "
                + "paper's input), or the limb direction q a q* (as (0, u), computed from the swing; net format "
                + "version 6); recorded in the net file as io.inputMode (net-format.md, datasets.md)")),
        entry("evolution.generations", new Help("integer ≥ 1", "50",
                "generations evaluated, the initial one included (Table I)")),
        entry("evolution.population", new Help("integer ≥ 2", "20", "individuals per generation (Table I)")),
        entry("evolution.maxHidden", new Help("integer ≥ 0", "30",
                "hidden nodes the genome can express (Table I: 20)")),
        entry("evolution.connectivity", new Help("\"gmlp\", \"layered\"", "\"gmlp\"", "possible links (see above)")),
        entry("evolution.hiddenLayers", new Help("integer, 0 to max(1, maxHidden)", "0",
                "hidden layers the genome divides its hidden nodes into; 0: undivided (see above)")),
        entry("evolution.evolveLinks", new Help("boolean", "true", "structure bits evolve (Table I)")),
        entry("evolution.evolveHidden", new Help("boolean", "true", "hidden markers evolve (Table I)")),
        entry("evolution.evolveEpochs", new Help("boolean", "true", "the epoch budget evolves (Table I)")),
        entry("evolution.evolveInitialStep", new Help("boolean", "false", "RPROP's initial step evolves")),
        entry("evolution.evolveActivations", new Help("boolean", "false", "each node's activation function evolves")),
        entry("evolution.evolveTemplates", new Help("boolean", "false", "the templates' gains evolve")),
        entry("evolution.activations", new Help("array of \"logistic\", \"tanh\", \"identity\"", "all three",
                "templates for evolved activations")),
        entry("evolution.hiddenActivation", new Help("template", "\"logistic\"",
                "hidden nodes' function otherwise (Table I: sigmoid)")),
        entry("evolution.outputActivation", new Help("template", "\"identity\"",
                "output nodes' function otherwise (Table I: linear)")),
        entry("evolution.regularizationWeight", new Help("number in [0, 1]", "0.01", "a2 (Table I)")),
        entry("evolution.tournamentSize", new Help("integer in [1, population]", "2",
                "tournament size (binary tournament)")),
        entry("evolution.winProbability", new Help("number in (0, 1]", "1",
                "probability that a tournament's best wins")),
        entry("evolution.crossoverRate", new Help("number in [0, 1]", "0.8",
                "probability of two-point crossover per pair")),
        entry("evolution.mutationRate", new Help("number in [0, 1] or null", "null",
                "per-bit flip probability; null means 1 / genome length")),
        entry("evolution.elitism", new Help("integer in [0, population − 1]", "1", "individuals copied unchanged")),
        entry("evolution.lamarckian", new Help("boolean", "true",
                "children start from their parent's trained weights")),
        entry("evolution.initialDensity", new Help("number in [0, 1]", "0.95",
                "share of structure bits and hidden markers set in the first generation (1: fully connected)")),
        entry("evolution.minEpochs", new Help("integer in [0, maxEpochs]", "1", "the epoch gene's lower bound")),
        entry("evolution.epochBits", new Help("integer in [1, 20]", "9", "bits of the epoch gene")),
        entry("evolution.seed", new Help("integer (64-bit)", "1", "the evolution's seed (--seed overrides it)")),
        entry("training.algorithm", new Help("\"rprop+\", \"rprop-\", \"irprop+\", \"irprop-\"", "\"irprop+\"",
                "RPROP variant")),
        entry("training.etaPlus", new Help("number in (1, 100]", "1.2", "step growth")),
        entry("training.etaMinus", new Help("number in (0, 1)", "0.5", "step shrink")),
        entry("training.initialStep", new Help("number > 0", "0.1", "first step (Table I's learning rate)")),
        entry("training.minStep", new Help("number in (0, initialStep]", "1e-6", "smallest step")),
        entry("training.maxStep", new Help("number ≥ initialStep", "50", "largest step")),
        entry("training.maxEpochs", new Help("integer ≥ 1", "500", "epoch budget (Table I)")),
        entry("training.stopError", new Help("number ≥ 0", "0.001", "stopping error (Table I)")),
        entry("training.stopMeasure", new Help("\"sse\", \"sse-per-pattern\", \"mse\"", "\"sse\"",
                "what stopError is compared with")),
        entry("training.weightInit", new Help("\"uniform\", \"fan-in\"", "\"uniform\"", "initial weights")),
        entry("training.initRange", new Help("number ≥ 0", "0.1", "initialisation range")),
        entry("training.hidden", new Help("integer ≥ 0", "20",
                "hidden nodes of evojoint train's default layered network")),
        entry("training.deadZone.percentile", new Help("number in [50, 100], or null for no dead zone", "null",
                "where the dead zone starts: this percentile of the network's turns of valid patterns (below)")),
        entry("training.deadZone.ratio", new Help("number in (1, 100]", "2",
                "the dead zone's end over its start (below)")),
        entry("training.deadZone.validPatterns", new Help("integer in [0, 1000000]", "2000",
                "how many valid patterns are drawn to calibrate the dead zone on; 0: the validation split's valid"
                        + " patterns (below)")));

    private KeyHelp() {
    }

    /** Every documented key. */
    public static Set<String> keys() {
        return HELP.keySet();
    }

    /** The documentation of {@code key}. @throws IllegalArgumentException for a key the docs do not list */
    public static Help of(String key) {
        Help h = HELP.get(key);
        if (h == null) {
            throw new IllegalArgumentException("no documented configuration key " + key);
        }
        return h;
    }

    /** The file's key for a documented key: {@code constraint.cone.center} is written {@code constraint.center}. */
    public static String fileKey(String key) {
        return key.replace("constraint.cone.", "constraint.").replace("constraint.polygon.", "constraint.");
    }

    /** A tooltip's text: the key and its meaning, then its type and default. */
    public static String tooltip(String key) {
        Help h = of(key);
        return fileKey(key) + ": " + h.meaning() + "\n" + h.type() + "; default " + h.defaultValue();
    }
}
