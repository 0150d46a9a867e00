package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.ToDoubleFunction;

import org.evojoint.config.ConstraintConfig;

/**
 * The complete cells of a sweep over a family of joints, grouped for the family and ablation reports: the family
 * entry is the sweep's first entry generated from a family, else its first labelled entry
 * ({@link SweepResults#familyEntry}), each of its values a joint named by its label; each combination of the other
 * entries' values is a <em>choice</em>, in the sweep's order (nested loops, the last entry fastest), the first
 * (every other entry at its first value, as the sweep file lists them) the baseline. A joint's kind is read from
 * its cells' constraint configuration, never from its label. Immutable.
 *
 * @param entry   the family entry's index in the sweep's entries
 * @param name    what its labels are called ({@code joint})
 * @param labels  every joint's label, in the family's order (complete or not)
 * @param columns the columns the choices are shown in ({@link SweepResults#columns} without the family's)
 * @param choices the choices with at least one complete cell, in the sweep's order
 */
record FamilyCells(int entry, String name, List<String> labels, List<String> columns, List<Choice> choices) {

    FamilyCells {
        labels = List.copyOf(labels);
        columns = List.copyOf(columns);
        choices = List.copyOf(choices);
    }

    /** A figure of a run's summary that the family report shows, by its column name. */
    record Measure(String name, ToDoubleFunction<CellSummary> of) {
        static final Measure MSE = new Measure("test MSE", CellSummary::testMse);
        static final Measure HIDDEN = new Measure("hidden nodes", CellSummary::hidden);
        static final Measure LINKS = new Measure("links", CellSummary::links);
        static final Measure ENDPOINT = new Measure("endpoint error", CellSummary::testEndpoint);
        static final Measure TRAIN_ENDPOINT = new Measure("train endpoint error", CellSummary::trainEndpoint);
        static final Measure DISTANCE = new Measure("4-D distance", CellSummary::testDistance4d);
        static final Measure ACCURACY = new Measure("validity accuracy", CellSummary::testAccuracy);
    }

    /** The joints a family-level figure is over: the cones, the polygons, or all. */
    enum Group {
        CONES("cones", ConstraintConfig.Shape.CONE), POLYGONS("polygons", ConstraintConfig.Shape.POLYGON),
        ALL("all", null);

        final String label;
        /** The kind of the group's joints; null for all. */
        final ConstraintConfig.Shape shape;

        Group(String label, ConstraintConfig.Shape shape) {
            this.label = label;
            this.shape = shape;
        }

        boolean holds(Joint j) {
            return shape == null || j.kind() == shape;
        }
    }

    /**
     * One joint under one choice: its position in the family, its label, its kind and its complete runs in repeat
     * order (at least one).
     */
    record Joint(int position, String label, ConstraintConfig.Shape kind, List<CellResult> runs) {
        Joint {
            runs = List.copyOf(runs);
        }

        /** The mean, sample sd, min and max of {@code m} over the joint's runs. */
        Stats stats(Measure m) {
            return Stats.of(runs, c -> m.of().applyAsDouble(c.summary()));
        }

        /** The run of repeat {@code r}, or null when it is not complete. */
        CellResult run(int r) {
            return runs.stream().filter(c -> c.repeat() == r).findFirst().orElse(null);
        }
    }

    /**
     * One choice: its 0-based index among the combinations of the other entries' values (0: the baseline), how
     * the report shows it ({@code evolution.lamarckian=true}; empty when only the family varies), its values
     * under {@link #columns}, and its joints with a complete run, in the family's order.
     */
    record Choice(int index, String label, List<String> shown, List<Joint> joints) {
        Choice {
            shown = List.copyOf(shown);
            joints = List.copyOf(joints);
        }

        boolean baseline() {
            return index == 0;
        }

        /** The joints of {@code g}. */
        List<Joint> joints(Group g) {
            return joints.stream().filter(g::holds).toList();
        }

        /** The joint at {@code position}, or null when it has no complete run. */
        Joint joint(int position) {
            return joints.stream().filter(j -> j.position() == position).findFirst().orElse(null);
        }
    }

    /**
     * The statistics of {@code m} over a group of joints: {@code ofMeans} over the joints' means over their runs
     * (its mean the family mean, its sd the sd over joints), {@code ofRuns} over all their runs.
     */
    record FamilyStats(int joints, int runs, Stats ofMeans, Stats ofRuns) {
        static FamilyStats of(List<Joint> joints, Measure m) {
            List<CellResult> all = joints.stream().flatMap(j -> j.runs().stream()).toList();
            return new FamilyStats(joints.size(), all.size(), Stats.of(joints, j -> j.stats(m).mean()),
                    Stats.of(all, c -> m.of().applyAsDouble(c.summary())));
        }

        /** The standard error of the family mean over joints: the sd over joints over the root of their number. */
        double standardError() {
            return joints < 2 ? Double.NaN : ofMeans.sd() / Math.sqrt(joints);
        }
    }

    /** The family cells of {@code s}, or null when it has no labelled entry. */
    static FamilyCells of(SweepResults s) {
        int f = s.familyEntry();
        if (f < 0) {
            return null;
        }
        List<SweepEntry> entries = s.entries();
        SweepEntry family = entries.get(f);
        int column = 0;
        for (int e = 0; e < f; e++) {
            column += entries.get(e).labelled() ? 1 : entries.get(e).keys().size();
        }
        List<String> columns = new ArrayList<>(s.columns());
        columns.remove(column);
        Map<Integer, Map<Integer, List<CellResult>>> byChoice = new TreeMap<>();
        for (CellResult c : s.cells()) {
            byChoice.computeIfAbsent(choiceIndex(entries, f, c), k -> new TreeMap<>())
                    .computeIfAbsent(c.picks().get(f), k -> new ArrayList<>()).add(c);
        }
        List<Choice> choices = new ArrayList<>();
        for (Map.Entry<Integer, Map<Integer, List<CellResult>>> choice : byChoice.entrySet()) {
            CellResult first = choice.getValue().values().iterator().next().get(0);
            List<String> shown = new ArrayList<>(s.shown(first));
            shown.remove(column);
            List<Joint> js = new ArrayList<>();
            choice.getValue().forEach((p, runs) -> js.add(new Joint(p, family.labels().get(p), runs.get(0).kind(),
                    runs)));
            choices.add(new Choice(choice.getKey(), s.describe(first, family.keys()), shown, js));
        }
        return new FamilyCells(f, family.name(), family.labels(), columns, choices);
    }

    /** The index of {@code c}'s combination of the values of every entry but {@code f}: the last entry fastest. */
    private static int choiceIndex(List<SweepEntry> entries, int f, CellResult c) {
        int index = 0;
        for (int e = 0; e < entries.size(); e++) {
            if (e != f) {
                index = index * entries.get(e).size() + c.picks().get(e);
            }
        }
        return index;
    }

    /** Whether the sweep varies anything beside the family (every other entry has a column): an ablation. */
    boolean ablation() {
        return !columns.isEmpty();
    }

    /** The groups that have a joint under some choice: cones, polygons (each when present), all. */
    List<Group> groups() {
        List<Group> out = new ArrayList<>();
        for (Group g : List.of(Group.CONES, Group.POLYGONS)) {
            if (choices.stream().anyMatch(c -> !c.joints(g).isEmpty())) {
                out.add(g);
            }
        }
        out.add(Group.ALL);
        return out;
    }
}
