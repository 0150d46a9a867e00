package org.evojoint.sweep;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

import org.evojoint.experiment.EvolutionRun;
import org.evojoint.io.AtomicFiles;
import org.evojoint.io.InputFileException;
import org.evojoint.io.Json;

/**
 * The index of a sweep directory, in two forms with the same content: {@code cells.csv} (one row per cell: id,
 * index, combination, repeat, one column per varied key holding its value as JSON, the seeds, the run directory
 * and the status) and {@code cells.json} (the same, with the values keyed by their dotted keys and the path of
 * each cell's {@code summary.json}). Both are computed from what is on disk, so they depend on the cells' state
 * alone, never on which process or shard wrote them.
 */
public final class SweepIndex {

    public static final String CSV = "cells.csv";
    public static final String JSON = "cells.json";

    /** The state of a cell's run directory. */
    public enum Status {
        /** Nothing written yet. */
        PENDING,
        /** Started: its configuration (and maybe checkpoints) on disk, no final result. */
        PARTIAL,
        /** Its {@code summary.json} and {@code best-net.json} written, for this cell's seeds. */
        COMPLETE;

        public String label() {
            return name().toLowerCase(java.util.Locale.ROOT);
        }
    }

    private SweepIndex() {
    }

    /** The status of {@code cell} in the sweep directory {@code dir}. */
    public static Status status(Path dir, SweepCell cell) {
        Path run = dir.resolve(cell.dir());
        if (!Files.exists(run.resolve(EvolutionRun.CONFIG))) {
            return Status.PENDING;
        }
        return isComplete(run, cell) ? Status.COMPLETE : Status.PARTIAL;
    }

    /**
     * Whether the run directory {@code run} holds {@code cell}'s final result: its best net, and a
     * {@code summary.json} that reads and records the cell's seeds and all its generations.
     */
    static boolean isComplete(Path run, SweepCell cell) {
        Path summary = run.resolve(EvolutionRun.SUMMARY);
        if (!Files.exists(summary) || !Files.exists(run.resolve(EvolutionRun.BEST_NET))) {
            return false;
        }
        JsonNode s;
        try {
            s = Json.readTree(summary);
        } catch (InputFileException e) {
            return false;
        }
        return s.path("evolutionSeed").asLong() == cell.evolutionSeed()
                && s.path("datasetSeed").asLong() == cell.datasetSeed()
                && s.path("generations").asInt() == cell.config().evolution().generations();
    }

    /** Writes both index files of {@code sweep} into {@code dir}, from the cells' state on disk. */
    static void write(Sweep sweep, Path dir) {
        StringBuilder csv = new StringBuilder("id,index,combination,repeat");
        for (SweepSpec.Vary v : sweep.spec().vary()) {
            if (v.labelled()) {
                csv.append(',').append(v.name());
            }
            v.keys().forEach(k -> csv.append(',').append(csvField(k)));
        }
        csv.append(",datasetSeed,evolutionSeed,dir,status\n");
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        root.put("sweep", sweep.spec().name());
        ArrayNode keys = root.putArray("keys");
        sweep.spec().keys().forEach(keys::add);
        if (sweep.spec().labelled()) {
            ArrayNode names = root.putArray("labels");
            sweep.spec().vary().stream().filter(SweepSpec.Vary::labelled).forEach(v -> names.add(v.name()));
        }
        root.put("repeats", sweep.spec().repeats());
        ArrayNode cells = root.putArray("cells");
        for (SweepCell c : sweep.cells()) {
            Status st = status(dir, c);
            csv.append(c.id()).append(',').append(c.index()).append(',').append(c.combination()).append(',')
                    .append(c.repeat());
            ObjectNode o = cells.addObject();
            o.put("id", c.id());
            o.put("index", c.index());
            o.put("combination", c.combination());
            o.put("repeat", c.repeat());
            ObjectNode values = o.putObject("values");
            List<String> keyList = sweep.spec().keys();
            List<JsonNode> vs = c.values();
            int k = 0, l = 0;
            for (SweepSpec.Vary v : sweep.spec().vary()) {
                if (v.labelled()) {
                    csv.append(',').append(csvField(c.labels().get(l++)));
                }
                for (int m = 0; m < v.keys().size(); m++, k++) {
                    csv.append(',').append(csvField(Sweep.compact(vs.get(k))));
                    values.set(keyList.get(k), vs.get(k));
                }
            }
            if (sweep.spec().labelled()) {
                ObjectNode labels = o.putObject("labels");
                l = 0;
                for (SweepSpec.Vary v : sweep.spec().vary()) {
                    if (v.labelled()) {
                        labels.put(v.name(), c.labels().get(l++));
                    }
                }
            }
            csv.append(',').append(c.datasetSeed()).append(',').append(c.evolutionSeed()).append(',')
                    .append(c.dir()).append(',').append(st.label()).append('\n');
            o.put("datasetSeed", c.datasetSeed());
            o.put("evolutionSeed", c.evolutionSeed());
            o.put("dir", c.dir());
            o.put("status", st.label());
            o.put("summary", c.dir() + "/" + EvolutionRun.SUMMARY);
        }
        AtomicFiles.writeString(dir.resolve(CSV), csv.toString());
        AtomicFiles.writeString(dir.resolve(JSON), Json.write(root));
    }

    /** RFC 4180: a field with a comma, quote or line break is quoted, quotes doubled. */
    static String csvField(String s) {
        if (s.indexOf(',') < 0 && s.indexOf('"') < 0 && s.indexOf('\n') < 0 && s.indexOf('\r') < 0) {
            return s;
        }
        return '"' + s.replace("\"", "\"\"") + '"';
    }
}
