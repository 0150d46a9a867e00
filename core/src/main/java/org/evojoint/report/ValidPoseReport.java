package org.evojoint.report;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;

import org.evojoint.config.DeadZoneSpec;
import org.evojoint.correction.BoundaryJump;
import org.evojoint.metrics.ValidTurns;
import org.evojoint.report.FamilyCells.Choice;
import org.evojoint.report.FamilyCells.Group;
import org.evojoint.report.FamilyCells.Joint;

/**
 * The table {@code valid-poses} of a sweep over a family (docs/reports.md): per choice, per joint and per group of
 * joints, how the runs' best networks treat valid poses without and with a dead zone ({@link ValidPoses}), beside
 * issue 9's aim: at least 99 % of valid orientations turned by less than 0.25 degree, the invalid patterns' error
 * not worse, no jump across the boundary beyond the exact correction's.
 */
final class ValidPoseReport {

    /** Issue 9's aim for the share of valid orientations turned by less than 0.25 degree. */
    static final double AIM_SHARE = 0.99;

    private ValidPoseReport() {
    }

    /**
     * A figure of a run's {@link ValidPoses}, its column name, whether it is shown in percent, and whether its worst
     * run is the smallest (the share left alone) rather than the largest (errors, zones, jumps).
     */
    private record Column(String name, ToDoubleFunction<ValidPoses> of, boolean percent, boolean worstIsMin) {
        Column(String name, ToDoubleFunction<ValidPoses> of, boolean percent) {
            this(name, of, percent, false);
        }
    }

    private static final List<Column> COLUMNS = List.of(
            new Column("valid < 0.25 deg, no zone (%)", ValidPoses::shareWithout, true),
            new Column("valid < 0.25 deg, zone (%)", ValidPoses::shareWith, true, true),
            new Column("invalid endpoint error, no zone", ValidPoses::invalidWithout, false),
            new Column("invalid endpoint error, zone", ValidPoses::invalidWith, false),
            new Column("invalid error change, zone (%)", ValidPoses::invalidChange, true),
            new Column("zone start (deg)", p -> p.zone().startDeg(), false),
            new Column("zone end (deg)", p -> p.zone().endDeg(), false),
            new Column("boundary jump, zone (deg)", ValidPoses::jumpNetDeg, false),
            new Column("boundary jump, exact (deg)", ValidPoses::jumpExactDeg, false));

    static Table table(FamilyCells f, CellDatasets data) {
        Map<String, ValidPoses> poses = new HashMap<>();
        int calibrated = 0, runs = 0;
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                for (CellResult r : j.runs()) {
                    ValidPoses p = ValidPoses.of(r, data.dataset(r));
                    poses.put(r.id(), p);
                    runs++;
                    calibrated += p.zoneCalibrated() ? 1 : 0;
                }
            }
        }
        List<String> cols = new ArrayList<>(f.columns());
        cols.addAll(List.of(f.name(), "kind", "runs", "valid check patterns", "valid calibration patterns",
                "runs with >= 99 % below 0.25 deg, zone"));
        for (Column c : COLUMNS) {
            cols.add(c.name() + " mean");
            cols.add(c.name() + (c.worstIsMin() ? " min" : " max"));
        }
        List<List<Table.Cell>> rows = new ArrayList<>();
        for (Choice c : f.choices()) {
            for (Joint j : c.joints()) {
                rows.add(row(c, j.label(), j.kind().label(), j.runs(), List.of(j), poses));
            }
            for (Group g : f.groups()) {
                List<Joint> joints = c.joints(g);
                if (!joints.isEmpty()) {
                    List<CellResult> all = joints.stream().flatMap(j -> j.runs().stream()).toList();
                    rows.add(row(c, "mean over " + joints.size() + (joints.size() == 1 ? " joint" : " joints"),
                            g.label, all, joints, poses));
                }
            }
        }
        String zones = calibrated == runs ? "calibrated by the report as `\"deadZone\": {}` would calibrate it during"
                + " the run (the runs had none): on " + DeadZoneSpec.DEFAULT.validPatterns() + " valid patterns drawn"
                + " for it from the run's dataset settings, independent of its splits, the 99.5th percentile of their"
                + " turns and an end twice the start" : calibrated == 0 ? "each net's own (`io.deadZone`)"
                : "each net's own where it has one (" + (runs - calibrated) + " runs), else calibrated by the report"
                + " as `\"deadZone\": {}` would (" + calibrated + " runs)";
        return new Table("valid-poses", "Valid poses: the dead zone on the family", "Best network of each complete run,"
                + " without a dead zone and with one (docs/valid-poses.md); the zone is " + zones + ". The shares of"
                + " valid orientations are measured on a check sample of " + ValidPoses.CHECK_PATTERNS + " valid"
                + " patterns per run, drawn from the run's dataset settings independently of its splits and of the"
                + " zone's calibration sample (a test split holds a few hundred valid patterns, a small cone's a"
                + " handful: too few to tell 99 % from 99.5 %); the invalid patterns' errors on the test split."
                + " `valid check patterns` and `valid calibration patterns` are summed over the row's runs. A joint's"
                + " row:"
                + " the mean over its runs and the min (share) or max (the others) over them; a group's"
                + " row: the mean over its joints of their means, and the min or max over all its runs. Issue 9's aim:"
                + " at least " + Math.round(100 * AIM_SHARE) + " % of valid orientations turned by less than "
                + ValidTurns.SMALL_DEG + " degree, the invalid patterns' endpoint error not worse (a change of 0 % or"
                + " below), and no jump of the corrected orientation across the boundary beyond the exact"
                + " correction's (each run's largest change between orientations " + BoundaryJump.DEFAULT_DELTA_DEG
                + " degree either side of the boundary, " + BoundaryJump.DEFAULT_DRAWS + " directions, the same"
                + " for every run). A share is empty where the check sample could not be drawn, and a zone is none"
                + " (0 to 0) where no valid pattern could be drawn to calibrate it on.", cols, rows);
    }

    private static List<Table.Cell> row(Choice c, String joint, String kind, List<CellResult> runs,
                                        List<Joint> joints, Map<String, ValidPoses> poses) {
        List<Table.Cell> r = new ArrayList<>();
        c.shown().forEach(v -> r.add(Table.text(v)));
        r.add(Table.text(joint));
        r.add(Table.text(kind));
        r.add(Table.number(runs.size()));
        r.add(Table.number(runs.stream().mapToInt(x -> poses.get(x.id()).validCheck()).sum()));
        r.add(Table.number(runs.stream().mapToInt(x -> poses.get(x.id()).validCalibration()).sum()));
        r.add(Table.number(runs.stream().filter(x -> poses.get(x.id()).shareWith() >= AIM_SHARE).count()));
        for (Column col : COLUMNS) {
            double scale = col.percent() ? 100 : 1;
            // the mean over the joints of each joint's mean over its runs (one joint: its mean over its runs)
            double mean = mean(joints.stream().mapToDouble(j -> mean(j.runs().stream()
                    .mapToDouble(x -> col.of().applyAsDouble(poses.get(x.id()))).toArray())).toArray());
            double[] all = runs.stream().mapToDouble(x -> col.of().applyAsDouble(poses.get(x.id())))
                    .filter(v -> !Double.isNaN(v)).toArray();
            double extreme = all.length == 0 ? Double.NaN : col.worstIsMin() ? Stats.of(all).min()
                    : Stats.of(all).max();
            r.add(Table.number(scale * mean, 4));
            r.add(Table.number(scale * extreme, 4));
        }
        return r;
    }

    /** The mean of the values that are numbers; NaN when none is. */
    private static double mean(double[] values) {
        double[] v = java.util.Arrays.stream(values).filter(x -> !Double.isNaN(x)).toArray();
        return v.length == 0 ? Double.NaN : Stats.of(v).mean();
    }
}
