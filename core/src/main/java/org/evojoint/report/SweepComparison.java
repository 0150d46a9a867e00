package org.evojoint.report;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import org.evojoint.config.ConstraintConfig;
import org.evojoint.io.InputException;
import org.evojoint.quaternion.Vec3;
import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.Joint;

/**
 * A sweep over a family set against a baseline sweep over the same joints ({@code report --baseline}): the
 * family cells of the sweep, its choices after one more, the baseline sweep's first choice, so that the ablation
 * table and figures ({@link AblationReport}) compare each of the sweep's choices with another sweep's runs.
 * <p>
 * Two cells pair when they are the same joint (the same label, limb axis and constraint) and the same repeat with
 * the same dataset seed, so the same validation and test orientations: two sweeps whose cells were given the same
 * seeds, as samples/sweeps/family-direction.json's are family.json's. A baseline run without such a partner in the
 * sweep is left out, so the baseline's family means are over the runs compared. Only the baseline sweep's first
 * choice is used (a family-only sweep has just one).
 */
final class SweepComparison {

    private SweepComparison() {
    }

    /** Thrown when the two sweeps have no family or not a single pair of cells. */
    static final class NoPairException extends InputException {
        private static final long serialVersionUID = 1L;

        NoPairException(String message) {
            super(message);
        }
    }

    /**
     * The family cells {@code f} of {@code sweep} (null when it has none) with {@code base}'s first choice as the
     * baseline (index 0) and the sweep's choices after it, shown under a first column {@code sweep} with each
     * sweep's name.
     */
    static FamilyCells of(FamilyCells f, SweepResults sweep, SweepResults base) {
        FamilyCells b = FamilyCells.of(base);
        if (f == null || b == null) {
            throw new NoPairException((f == null ? sweep : base).dir() + ": the sweep varies no family (no"
                    + " labelled entry), so its cells cannot be paired joint by joint; --baseline compares two"
                    + " sweeps over one family");
        }
        String name = name(sweep), baseName = name(base);
        if (name.equals(baseName)) {
            name = sweep.dir().toString();
            baseName = base.dir().toString();
        }
        // the sweep's cells by what makes a pair: joint (label, limb, constraint), repeat and dataset seed
        Map<Key, Integer> positions = new HashMap<>();
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                j.runs().forEach(r -> positions.put(Key.of(j.label(), r), j.position()));
            }
        }
        List<Joint> baseJoints = new ArrayList<>();
        Choice first = b.choices().get(0);
        Map<Integer, List<CellResult>> byPosition = new TreeMap<>();
        for (Joint j : first.joints()) {
            for (CellResult r : j.runs()) {
                Integer p = positions.get(Key.of(j.label(), r));
                if (p != null) {
                    byPosition.computeIfAbsent(p, k -> new ArrayList<>()).add(r);
                }
            }
        }
        if (byPosition.isEmpty()) {
            throw new NoPairException(sweep.dir() + " and " + base.dir() + " have no pair of complete cells of the"
                    + " same joint (label, limb axis and constraint), repeat and dataset seed; --baseline compares"
                    + " two sweeps run with the same seeds over one family");
        }
        // a pair's label is the sweep's joint's at that position
        byPosition.forEach((p, runs) -> baseJoints.add(new Joint(p, f.labels().get(p), runs.get(0).kind(), runs)));
        List<String> blanks = f.columns().stream().map(c -> "").toList();
        List<String> baseShown = new ArrayList<>(List.of(baseName));
        baseShown.addAll(blanks);
        List<Choice> choices = new ArrayList<>();
        choices.add(new Choice(0, "baseline: " + baseName, baseShown, baseJoints));
        for (Choice c : f.choices()) {
            List<String> shown = new ArrayList<>(List.of(name));
            shown.addAll(c.shown());
            choices.add(new Choice(c.index() + 1, c.label().isEmpty() ? name : name + ", " + c.label(), shown,
                    c.joints()));
        }
        List<String> columns = new ArrayList<>(List.of("sweep"));
        columns.addAll(f.columns());
        return new FamilyCells(f.entry(), f.name(), f.labels(), columns, choices);
    }

    /** How a sweep is named in the comparison: its name, else its directory's. */
    static String name(SweepResults s) {
        return s.name().isEmpty() ? s.dir().getFileName().toString() : s.name();
    }

    /** What two cells must share to pair. */
    private record Key(String label, Vec3 limbAxis, ConstraintConfig constraint, int repeat, long datasetSeed) {
        static Key of(String label, CellResult c) {
            return new Key(label, c.config().limbAxis(), c.config().constraint(), c.repeat(), c.datasetSeed());
        }
    }
}
