package org.evojoint.dataset;

import java.util.EnumMap;
import java.util.Map;

import org.evojoint.constraint.Joint;
import org.evojoint.io.InputException;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.quaternion.Vec3;
import org.evojoint.random.Rng;

/**
 * Generates the splits of a dataset for a joint.
 *
 * <p>Each split draws from its own random stream, {@code Rng.stream(seed, splitIndex)}, so changing the size
 * of one split leaves the others unchanged. For every draw: sample {@code q}; compute its exact correction;
 * exclude (and count) invalid points without a unique nearest boundary point; when balancing, skip draws
 * whose class is already full; choose the input's hemisphere; compute the target from the chosen input.
 *
 * <p>Balancing is one {@link Quota} per split: by validity in every split ({@code invalidShare}), or by the
 * distance to the boundary in the training split alone ({@link BoundaryFocus}). The validation and test splits
 * of a boundary focus are therefore the ones drawn without it, bit for bit.
 */
public final class DatasetGenerator {

    /**
     * Draws allowed per requested pattern (with a floor of {@link #MIN_BUDGET}): balancing supports classes that
     * turn up in at least about one draw in 2,000.
     */
    static final long DRAWS_PER_PATTERN = 2_000;
    static final long MIN_BUDGET = 2_000_000;
    /** How often the feasibility of the remaining work is re-estimated. */
    static final long PROBE_DRAWS = 100_000;

    private DatasetGenerator() {
    }

    /** Thrown when balancing asks for a class the constraint almost never produces. */
    public static final class BalancingException extends InputException {
        private static final long serialVersionUID = 1L;
        private final double share;

        BalancingException(String message, double share) {
            super(message);
            this.share = share;
        }

        /**
         * The share of the draws so far that were of the class that could not be filled (for an invalid share,
         * the valid or invalid draws), so that a caller can say it in its own words; NaN when no class was short
         * (too many draws without a unique nearest boundary point).
         */
        public double share() {
            return share;
        }
    }

    public static Dataset generate(Joint joint, DatasetSpec spec) {
        Map<Split, PatternSet> sets = new EnumMap<>(Split.class);
        Map<Split, Integer> excluded = new EnumMap<>(Split.class);
        for (Split split : Split.values()) {
            int[] excl = new int[1];
            sets.put(split, generateSplit(joint, spec, split, excl));
            excluded.put(split, excl[0]);
        }
        return new Dataset(sets, excluded);
    }

    private static PatternSet generateSplit(Joint joint, DatasetSpec spec, Split split, int[] excludedOut) {
        int size = spec.size(split);
        Rng rng = Rng.stream(spec.seed(), split.ordinal());
        Quota quota = Quota.of(spec, split, size);
        Joint.Corrector corrector = joint.newCorrector();
        Vec3 axis = joint.limb().restDirection();
        PatternSet.Builder out = new PatternSet.Builder(size);
        double[] q = new double[4], k = new double[4], target = new double[4], corrected = new double[4];
        int excluded = 0;
        long draws = 0;
        long budget = Math.max(MIN_BUDGET, DRAWS_PER_PATTERN * size);
        while (out.size() < size) {
            if (++draws % PROBE_DRAWS == 0) {
                checkFeasible(quota, split, draws, budget, excluded);
            }
            spec.sampler().sample(rng, joint, q);
            boolean valid = corrector.correction(q, 0, k, 0);
            if (!valid && !corrector.lastUnique()) {
                excluded++;
                continue;
            }
            boolean marked = quota != null && quota.marks(valid, corrector.lastDistance());
            if (quota != null && !quota.draw(marked)) {
                continue;
            }
            switch (spec.hemisphere()) {
                case CANONICAL:
                    canonicalize(q);
                    break;
                case BOTH:
                    if (rng.nextBoolean()) {
                        for (int c = 0; c < 4; c++) {
                            q[c] = -q[c];
                        }
                    }
                    break;
                default:
                    break;
            }
            target(spec, axis, q, k, corrected, target);
            out.add(q, target, valid);
        }
        excludedOut[0] = excluded;
        return out.build();
    }

    /**
     * The target of the chosen input {@code q} with correction {@code k} into {@code target}. On the input's
     * hemisphere: {@code k}, or {@code k q} (already there: {@code <k q, q> = k.w >= 0}). On the canonical one the
     * same times the sign that gives {@code k q} a non-negative {@code w}, applied by negation: exact, so a valid
     * input's correction is exactly {@code +-1}, and where the sign is 1 the target is the input sheet's, bit for
     * bit. Target {@code endpoint}: {@code (0, b)} with {@code b = (k q) a (k q)*} for the limb's rest direction
     * {@code a}, which is {@code q a q*} bit for bit when {@code k} is the identity (and for {@code -q} as for
     * {@code q}). {@code corrected} is scratch space.
     */
    static void target(DatasetSpec spec, Vec3 a, double[] q, double[] k, double[] corrected, double[] target) {
        QuaternionArrays.multiply(k, 0, q, 0, corrected, 0);
        if (spec.target() == TargetKind.ENDPOINT) {
            target[0] = 0;
            QuaternionArrays.rotate(corrected[0], corrected[1], corrected[2], corrected[3], a.x(), a.y(), a.z(),
                    target, 1);
            return;
        }
        boolean correction = spec.target() == TargetKind.CORRECTION;
        double sign = spec.targetHemisphere().sign(corrected, 0);
        for (int c = 0; c < 4; c++) {
            // k depends on the rotation only, not on q's sign; k q is on the input's side
            target[c] = sign * (correction ? k[c] : corrected[c]);
        }
    }

    /**
     * Refuses, early, a split that rejection sampling cannot fill within {@code budget} draws: extrapolates from
     * the rate at which each still-missing class has been drawn so far.
     */
    private static void checkFeasible(Quota quota, Split split, long draws, long budget, int excluded) {
        double needed = quota == null ? draws : quota.drawsNeeded(draws);
        if (needed <= budget && draws < budget) {
            return;
        }
        if (quota == null) {
            throw new BalancingException(String.format("cannot generate the %s split: %d of %d draws were excluded"
                    + " (no unique nearest boundary point)", split.label(), excluded, draws), Double.NaN);
        }
        throw new BalancingException(quota.failure(split, draws, needed, budget), quota.shortShare(draws));
    }

    /** {@link org.evojoint.quaternion.Quaternion#canonical()} in place. */
    static void canonicalize(double[] q) {
        double first = q[0] != 0 ? q[0] : (q[1] != 0 ? q[1] : (q[2] != 0 ? q[2] : q[3]));
        if (first < 0) {
            for (int c = 0; c < 4; c++) {
                q[c] = -q[c];
            }
        }
    }
}
