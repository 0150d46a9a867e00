package org.evojoint.dataset;

import java.util.Locale;

import org.evojoint.io.Checks;

/**
 * Rejection sampling of one split towards an exact count of "marked" patterns: the invalid ones
 * ({@code dataset.invalidShare}, every split) or those near the boundary ({@link BoundaryFocus}, the training split
 * only). Counts what has been drawn and kept of each class, so that the generator skips draws of a full class and
 * can extrapolate, from the rates so far, whether the budget of draws suffices. Mutable; one per split.
 */
final class Quota {

    private final DatasetSpec spec;
    /** True for a boundary focus, false for the invalid share. */
    private final boolean byBoundary;
    private final int wantMarked, wantOther;
    private int haveMarked, haveOther;
    private long drawnMarked, drawnOther;

    private Quota(DatasetSpec spec, boolean byBoundary, int wantMarked, int size) {
        this.spec = spec;
        this.byBoundary = byBoundary;
        this.wantMarked = wantMarked;
        this.wantOther = size - wantMarked;
    }

    /** The quota of {@code split} (of {@code size} patterns) under {@code spec}, or null when it has none. */
    static Quota of(DatasetSpec spec, Split split, int size) {
        if (spec.invalidShare().isPresent()) {
            return new Quota(spec, false, (int) Math.round(spec.invalidShare().getAsDouble() * size), size);
        }
        if (spec.boundaryFocus().isPresent() && split == Split.TRAIN) {
            return new Quota(spec, true, spec.boundaryFocus().get().nearCount(size), size);
        }
        return null;
    }

    /**
     * Whether a draw with this validity and distance to the boundary (radians) is of the marked class.
     */
    boolean marks(boolean valid, double distanceRad) {
        return byBoundary ? spec.boundaryFocus().get().isNear(distanceRad) : !valid;
    }

    /** Counts a draw of the class {@code marked}; whether to keep it (its class is not full yet). */
    boolean draw(boolean marked) {
        if (marked) {
            drawnMarked++;
            if (haveMarked >= wantMarked) {
                return false;
            }
            haveMarked++;
        } else {
            drawnOther++;
            if (haveOther >= wantOther) {
                return false;
            }
            haveOther++;
        }
        return true;
    }

    /** The draws that filling both classes would take, extrapolated from {@code draws} so far. */
    double drawsNeeded(long draws) {
        double needed = draws;
        int missingMarked = wantMarked - haveMarked, missingOther = wantOther - haveOther;
        if (missingOther > 0) {
            needed = Math.max(needed, draws + missingOther * (double) draws / Math.max(drawnOther, 1));
        }
        if (missingMarked > 0) {
            needed = Math.max(needed, draws + missingMarked * (double) draws / Math.max(drawnMarked, 1));
        }
        return needed;
    }

    /** Whether the unmarked class is the short one: the one short, or the rarer of the two when both are. */
    private boolean otherShort() {
        int missingMarked = wantMarked - haveMarked, missingOther = wantOther - haveOther;
        return missingOther > 0 && (missingMarked <= 0 || drawnOther <= drawnMarked);
    }

    /** The share of {@code draws} that were of the short class ({@link #otherShort}). */
    double shortShare(long draws) {
        return (double) (otherShort() ? drawnOther : drawnMarked) / draws;
    }

    /** The one-line message of a quota that {@code budget} draws cannot fill. */
    String failure(Split split, long draws, double needed, long budget) {
        boolean otherMissing = otherShort();
        int missing = otherMissing ? wantOther - haveOther : wantMarked - haveMarked;
        double share = shortShare(draws);
        if (!byBoundary) {
            String cls = otherMissing ? "valid" : "invalid";
            return String.format(Locale.ROOT, "cannot balance the %s split to an invalid share of %s: only %.4f%% of"
                    + " draws are %s, so %d more %s patterns would take about %.3g draws (the limit is %d)",
                    split.label(), spec.invalidShare().getAsDouble(), 100.0 * share, cls, missing, cls,
                    needed, budget);
        }
        BoundaryFocus f = spec.boundaryFocus().get();
        String cls = otherMissing ? "farther from the boundary" : "near the boundary";
        String fix = otherMissing ? "narrow the band or raise the share" : "widen the band or lower the share";
        return String.format(Locale.ROOT, "cannot give the %s split a dataset.boundaryShare of %s within"
                + " dataset.boundaryBandDeg %s: only %.4f%% of draws are %s, so %d more such patterns would take"
                + " about %.3g draws (the limit is %d); %s", split.label(), Checks.format(f.share()),
                Checks.format(f.bandDeg()), 100.0 * share, cls, missing, needed, budget, fix);
    }
}
