package org.evojoint.report;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import com.fasterxml.jackson.databind.JsonNode;

import org.evojoint.config.ConfigReader;
import org.evojoint.config.RunConfig;
import org.evojoint.dataset.PatternSet;
import org.evojoint.dataset.TargetKind;
import org.evojoint.experiment.EvolutionRun;
import org.evojoint.io.InputFileException;
import org.evojoint.io.InvalidValueException;
import org.evojoint.io.Json;
import org.evojoint.metrics.ErrorReport;
import org.evojoint.metrics.Metrics;
import org.evojoint.netfile.NetFile;

/**
 * The complete cells of a sweep directory (docs/sweeps.md), read from {@code sweep.json}, {@code cells.json} and
 * each cell's {@code config.json} and {@code summary.json}: all a report needs, so that it works on a reduced copy
 * holding only those files (and {@code best-net.json}, {@code generations.csv}, {@code cells.csv}). The varied
 * values are read as JSON, whatever the keys, and shown by their compact JSON text; the values of a labelled
 * entry (a family's joints, or any entry that gives {@code labels}) by {@code name=label} instead
 * ({@link #columns}, {@link #shown}, {@link #describe}).
 *
 * <p>A cell is complete when its {@code best-net.json} and its {@code summary.json} are there and the summary
 * records the cell's seeds (those of {@code cells.json}) and every generation of its configuration, the rule of
 * {@link org.evojoint.sweep.SweepIndex}, checked on disk rather than taken from the index so that a sweep still
 * running reports every cell finished so far. A {@code summary.json} that exists but does not read is refused:
 * its files are written atomically, so it is damaged, not half-written. Immutable.
 *
 * @param dir         the sweep directory
 * @param name        the sweep's name ({@code sweep.json})
 * @param description its description
 * @param keys        the varied keys, in the sweep's order
 * @param entries     the entries of {@code sweep.json}'s {@code vary} those keys belong to, in order
 * @param repeats     repeats per combination
 * @param totalCells  cells of the sweep, complete or not
 * @param cells       the complete cells, in the sweep's order
 */
public record SweepResults(Path dir, String name, String description, List<String> keys, List<SweepEntry> entries,
                           int repeats, int totalCells, List<CellResult> cells) {

    public static final String SWEEP_FILE = "sweep.json";
    public static final String INDEX_FILE = "cells.json";

    public SweepResults {
        keys = List.copyOf(keys);
        entries = List.copyOf(entries);
        cells = List.copyOf(cells);
        if (!keys.equals(entries.stream().flatMap(e -> e.keys().stream()).toList())) {
            throw new IllegalArgumentException("the entries' keys " + entries + " are not the keys " + keys);
        }
    }

    /** Reads the sweep directory {@code dir}; refuses (one-line {@link InputFileException}) what is no sweep. */
    public static SweepResults read(Path dir) {
        if (!Files.exists(dir)) {
            throw new InputFileException(dir, "does not exist");
        }
        if (!Files.isDirectory(dir)) {
            throw new InputFileException(dir, "is not a directory; give a sweep directory");
        }
        for (String f : List.of(SWEEP_FILE, INDEX_FILE)) {
            if (!Files.isRegularFile(dir.resolve(f))) {
                throw new InputFileException(dir, "is not a sweep directory (it has no " + f + ")");
            }
        }
        JsonNode sweep = Json.readTree(dir.resolve(SWEEP_FILE));
        Path indexFile = dir.resolve(INDEX_FILE);
        JsonNode index = Json.readTree(indexFile);
        List<String> keys = new ArrayList<>();
        for (JsonNode k : array(index, "keys", indexFile)) {
            keys.add(text(k, "keys[]", indexFile));
        }
        List<SweepEntry> vary = SweepEntry.read(sweep, dir.resolve(SWEEP_FILE));
        if (!keys.equals(vary.stream().flatMap(e -> e.keys().stream()).toList())) {
            throw new InputFileException(dir, "sweep.json varies " + vary.stream().flatMap(e -> e.keys().stream())
                    .toList() + " but cells.json lists the keys " + keys + "; they are not one sweep's files");
        }
        int repeats = index.path("repeats").asInt(1);
        List<JsonNode> entries = array(index, "cells", indexFile);
        int combinations = vary.stream().mapToInt(SweepEntry::size).reduce(1, (a, b) -> a * b);
        if (entries.size() != combinations * repeats) {
            throw new InputFileException(indexFile, "lists " + entries.size() + " cells, but sweep.json's "
                    + combinations + " combinations of " + repeats + " repeats make " + combinations * repeats);
        }
        List<CellResult> complete = new ArrayList<>();
        for (int i = 0; i < entries.size(); i++) {
            CellResult c = cell(dir, entries.get(i), i, keys, vary, indexFile);
            if (c != null) {
                complete.add(c);
            }
        }
        return new SweepResults(dir, sweep.path("name").asText(""), sweep.path("description").asText(""), keys,
                vary, repeats, entries.size(), complete);
    }

    /** Whether the sweep varies {@code key}. */
    public boolean varies(String key) {
        return keys.contains(key);
    }

    /** Whether any entry labels its values. */
    public boolean labelled() {
        return entries.stream().anyMatch(SweepEntry::labelled);
    }

    /**
     * The entry whose labels name a family's joints: the first entry generated from a family, else the first
     * labelled entry; -1 when no entry is labelled.
     */
    public int familyEntry() {
        for (int e = 0; e < entries.size(); e++) {
            if (entries.get(e).family() && entries.get(e).labelled()) {
                return e;
            }
        }
        for (int e = 0; e < entries.size(); e++) {
            if (entries.get(e).labelled()) {
                return e;
            }
        }
        return -1;
    }

    /**
     * The columns the varied values are shown in, entry by entry: a labelled entry's name ({@code joint}), each
     * key of any other entry; the varied keys themselves when no entry is labelled.
     */
    public List<String> columns() {
        List<String> out = new ArrayList<>();
        for (SweepEntry e : entries) {
            if (e.labelled()) {
                out.add(e.name());
            } else {
                out.addAll(e.keys());
            }
        }
        return out;
    }

    /** {@code c}'s values under {@link #columns}: a labelled entry's label, any other value's compact JSON. */
    public List<String> shown(CellResult c) {
        List<String> out = new ArrayList<>();
        int k = 0;
        for (int e = 0; e < entries.size(); e++) {
            SweepEntry entry = entries.get(e);
            if (entry.labelled()) {
                out.add(entry.labels().get(c.picks().get(e)));
                k += entry.keys().size();
            } else {
                for (int m = 0; m < entry.keys().size(); m++) {
                    out.add(c.label(k++));
                }
            }
        }
        return out;
    }

    /**
     * {@code joint=p01-concave-9v-Y, evolution.lamarckian=true}: {@code c}'s values at the varied keys not in
     * {@code except}, as {@link #shown} gives them, each after its column; a labelled entry with a key in
     * {@code except} shows its other keys' values as JSON. Empty when nothing is left.
     */
    public String describe(CellResult c, Collection<String> except) {
        StringBuilder sb = new StringBuilder();
        int k = 0;
        for (int e = 0; e < entries.size(); e++) {
            SweepEntry entry = entries.get(e);
            boolean whole = entry.keys().stream().noneMatch(except::contains);
            if (entry.labelled() && whole) {
                sb.append(sb.length() == 0 ? "" : ", ").append(entry.name()).append('=')
                        .append(entry.labels().get(c.picks().get(e)));
                k += entry.keys().size();
                continue;
            }
            for (String key : entry.keys()) {
                if (!except.contains(key)) {
                    sb.append(sb.length() == 0 ? "" : ", ").append(key).append('=').append(c.label(k));
                }
                k++;
            }
        }
        return sb.toString();
    }

    /**
     * {@code constraint.radiusDeg=20, joint=p01-concave-9v-Y} for a combination, or {@code base} when nothing
     * varies.
     */
    public String label(Combination c) {
        return keys.isEmpty() ? "base" : describe(c.first(), List.of());
    }

    /** The complete cells grouped by combination, in the sweep's order. */
    public List<Combination> combinations() {
        Map<Integer, List<CellResult>> by = new LinkedHashMap<>();
        for (CellResult c : cells) {
            by.computeIfAbsent(c.combination(), k -> new ArrayList<>()).add(c);
        }
        List<Combination> out = new ArrayList<>();
        by.forEach((k, v) -> out.add(new Combination(k, v)));
        return out;
    }

    /** The complete cells of the index entry {@code e}, or null when it is not complete. */
    private static CellResult cell(Path dir, JsonNode e, int i, List<String> keys, List<SweepEntry> vary,
                                   Path indexFile) {
        String where = "cells[" + i + "].";
        String id = text(e.get("id"), where + "id", indexFile);
        String rel = text(e.get("dir"), where + "dir", indexFile);
        JsonNode values = e.path("values");
        List<JsonNode> vs = new ArrayList<>();
        for (String k : keys) {
            JsonNode v = values.get(k);
            if (v == null) {
                throw new InputFileException(indexFile, where + "values: has no value for " + k);
            }
            vs.add(v);
        }
        long dataSeed = e.path("datasetSeed").asLong(), evoSeed = e.path("evolutionSeed").asLong();
        Path run = dir.resolve(rel);
        Path summaryFile = run.resolve(EvolutionRun.SUMMARY), configFile = run.resolve(EvolutionRun.CONFIG);
        if (!Files.isRegularFile(summaryFile) || !Files.isRegularFile(run.resolve(EvolutionRun.BEST_NET))
                || !Files.isRegularFile(configFile)) {
            return null;
        }
        CellSummary summary = CellSummary.of(Json.readTree(summaryFile), summaryFile);
        RunConfig config;
        try {
            config = ConfigReader.read(configFile);
        } catch (InvalidValueException ex) {
            throw new InputFileException(configFile, ex.getMessage());
        }
        if (summary.evolutionSeed() != evoSeed || summary.datasetSeed() != dataSeed
                || summary.generations() != config.evolution().generations()) {
            return null; // the summary of an earlier run of this directory: the cell is being run again
        }
        int combination = e.path("combination").asInt();
        CellResult cell = new CellResult(id, e.path("index").asInt(i), combination, e.path("repeat").asInt(), vs,
                picks(vary, combination), dataSeed, evoSeed, run, config, summary);
        if (config.dataset().target() != TargetKind.ENDPOINT) {
            return cell;
        }
        return new CellResult(cell.id(), cell.index(), combination, cell.repeat(), vs, cell.picks(), dataSeed,
                evoSeed, run, config, summary.withDistances4d(remeasuredTest(cell)));
    }

    /**
     * The test split's measures of an {@code endpoint} cell's best net, measured again on its dataset generated from
     * its configuration (with the net's dead zone, as the run measured them). Summaries written before the 4-D distance
     * compared corrections for every target record, for this target, the distance to the target {@code (0, b)},
     * which equals the endpoint error; measured again, the 4-D column of a study means the same for every cell,
     * whichever version wrote it ({@link Metrics}).
     */
    private static ErrorReport remeasuredTest(CellResult cell) {
        NetFile net = NetFile.read(cell.dir().resolve(EvolutionRun.BEST_NET));
        PatternSet test = CellDatasets.generate(cell).test(); // checked against the cell's dataset.csv if any
        return Metrics.evaluate(test, net.outputs(test), net.target(), net.targetHemisphere(), net.inputMode(),
                net.limbAxis(), Metrics.DEFAULT_THRESHOLD_DEG, net.deadZone());
    }

    /** Which value of each entry combination {@code c} takes: nested loops, the last entry changing fastest. */
    private static List<Integer> picks(List<SweepEntry> vary, int c) {
        Integer[] picks = new Integer[vary.size()];
        int rest = c;
        for (int e = picks.length - 1; e >= 0; e--) {
            picks[e] = rest % vary.get(e).size();
            rest /= vary.get(e).size();
        }
        return List.of(picks);
    }

    private static List<JsonNode> array(JsonNode o, String key, Path file) {
        JsonNode a = o.get(key);
        if (a == null || !a.isArray()) {
            throw new InputFileException(file, key + ": " + (a == null ? "missing" : "must be an array"));
        }
        List<JsonNode> out = new ArrayList<>();
        a.forEach(out::add);
        return out;
    }

    private static String text(JsonNode v, String key, Path file) {
        if (v == null || !v.isTextual()) {
            throw new InputFileException(file, key + ": " + (v == null ? "missing" : "must be a string"));
        }
        return v.asText();
    }

    /**
     * The complete cells of one combination of values, in repeat order. Immutable.
     *
     * @param index the 0-based combination
     * @param cells its complete cells (at least one)
     */
    public record Combination(int index, List<CellResult> cells) {
        public Combination {
            cells = List.copyOf(cells);
            if (cells.isEmpty()) {
                throw new IllegalArgumentException("a combination needs a cell");
            }
        }

        /** The first complete cell: its values are the combination's. */
        public CellResult first() {
            return cells.get(0);
        }
    }
}
