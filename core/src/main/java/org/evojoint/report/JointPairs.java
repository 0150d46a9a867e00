package org.evojoint.report;

import java.util.ArrayList;
import java.util.List;

import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.Joint;

/**
 * One joint's pairs under one choice: the test endpoint errors of the choice's runs and of the baseline's runs of
 * the same repeat and dataset seed (the same validation and test orientations: always so within a sweep, checked
 * across two), in repeat order. The ablation table's paired differences are made of these
 * ({@link AblationReport.Pairs}), and so is the per-joint table {@code ablation-joints} ({@link #table}), which
 * says where a choice helps and where it hurts. Immutable.
 *
 * @param joint      the choice's joint
 * @param errors     its runs' endpoint errors that have a pair
 * @param baseErrors the baseline's partners' endpoint errors, index for index
 */
record JointPairs(Joint joint, List<Double> errors, List<Double> baseErrors) {

    JointPairs {
        errors = List.copyOf(errors);
        baseErrors = List.copyOf(baseErrors);
        if (errors.size() != baseErrors.size()) {
            throw new IllegalArgumentException("a pair has two sides: " + errors.size() + " against "
                    + baseErrors.size());
        }
    }

    /** The pairs of {@code j} with the baseline's joint {@code b} at its position (none when b is null). */
    static JointPairs of(Joint j, Joint b) {
        List<Double> errors = new ArrayList<>(), base = new ArrayList<>();
        if (b != null) {
            for (CellResult run : j.runs()) {
                CellResult partner = b.run(run.repeat());
                if (partner != null && partner.datasetSeed() == run.datasetSeed()) {
                    errors.add(run.summary().testEndpoint());
                    base.add(partner.summary().testEndpoint());
                }
            }
        }
        return new JointPairs(j, errors, base);
    }

    boolean isEmpty() {
        return errors.isEmpty();
    }

    /**
     * The joint's differences as the ablation table pools a group's, for their statistics and paired standard
     * error (no per-joint means: they are one joint's).
     */
    AblationReport.Pairs pairs() {
        return new AblationReport.Pairs(differences(), List.of());
    }

    /** Each pair's choice minus baseline, in repeat order. */
    List<Double> differences() {
        List<Double> d = new ArrayList<>(errors.size());
        for (int i = 0; i < errors.size(); i++) {
            d.add(errors.get(i) - baseErrors.get(i));
        }
        return d;
    }

    /**
     * The table {@code ID-joints} (ID the ablation's or comparison's own), or null when no choice but the baseline
     * has a pair: per choice but the baseline and per joint with a pair, in the family's order, the joint's kind,
     * its pairs, the baseline's and the choice's mean endpoint error over those pairs, the mean difference, that
     * difference as a share of the baseline's mean (none where that is 0), its paired standard error, and the
     * pairs in which the choice is better.
     */
    static Table table(FamilyCells f, AblationReport.Naming n) {
        Choice baseline = AblationReport.baseline(f);
        if (baseline == null) {
            return null;
        }
        List<String> cols = new ArrayList<>(f.columns());
        cols.addAll(List.of(f.name(), "kind", "pairs", "baseline endpoint error mean", "endpoint error mean",
                "endpoint difference mean", "endpoint difference (% of baseline)", "endpoint difference paired SE",
                "pairs better"));
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (Choice c : f.choices().subList(1, f.choices().size())) {
            for (Joint j : c.joints()) {
                JointPairs p = of(j, baseline.joint(j.position()));
                if (p.isEmpty()) {
                    continue;
                }
                AblationReport.Pairs pairs = p.pairs();
                List<Double> d = pairs.differences();
                Stats diff = pairs.stats();
                double base = Stats.of(p.baseErrors(), x -> x).mean();
                List<Table.Cell> r = new ArrayList<>();
                c.shown().forEach(v -> r.add(Table.text(v)));
                r.add(Table.text(j.label()));
                r.add(Table.text(j.kind().label()));
                r.add(Table.number(d.size()));
                r.add(Table.number(base, 4));
                r.add(Table.number(Stats.of(p.errors(), x -> x).mean(), 4));
                r.add(Table.number(diff.mean(), 4));
                r.add(Table.number(base == 0 ? Double.NaN : 100 * diff.mean() / base, 3)); // no share of 0
                r.add(Table.number(pairs.standardError()));
                r.add(Table.number(d.stream().filter(x -> x < 0).count()));
                rows.add(r);
            }
        }
        if (rows.isEmpty()) {
            return null;
        }
        return new Table(n.id() + "-joints", n.title() + ": each choice's paired difference per joint", n.choices()
                + ". Per choice but the baseline and per joint (`" + f.name() + "`, in the family's order) with a"
                + " pair, a repeat whose cell of the choice and of the baseline are both complete with the same"
                + " dataset seed: `pairs`, the baseline's and the choice's mean test endpoint error (normalised"
                + " output) over those pairs, the mean of the differences (choice minus baseline; below zero the"
                + " choice is better), that mean as a share of the baseline's, its paired standard error (the"
                + " differences' sample standard deviation over the square root of their number; none for a single"
                + " pair), and `pairs better`, the pairs whose difference is below zero. The `" + n.id() + "` table"
                + " pools these joints per group. All evojoint's.", cols, rows);
    }
}
