package org.evojoint.dataset;

import java.util.EnumMap;
import java.util.Map;

import org.evojoint.constraint.Joint;
import org.evojoint.quaternion.QuaternionArrays;
import org.evojoint.random.Rng;

/**
 * Generates the splits of a dataset for a joint.
 *
 * <p>Each split draws from its own random stream, {@code Rng.stream(seed, splitIndex)}, so changing the size
 * of one split leaves the others unchanged. For every draw: sample {@code q}; compute its exact correction;
 * exclude (and count) invalid points without a unique nearest boundary point; when balancing, skip draws
 * whose class is already full; choose the input's hemisphere; compute the target from the chosen input.
 */
public final class DatasetGenerator {

    /** Rejection sampling gives up after this many draws per requested pattern (plus a fixed allowance). */
    static final long MAX_DRAWS_PER_PATTERN = 10_000;

    private DatasetGenerator() {
    }

    /** Thrown when balancing asks for a class the constraint almost never produces. */
    public static final class BalancingException extends IllegalArgumentException {
        private static final long serialVersionUID = 1L;

        BalancingException(String message) {
            super(message);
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
        int wantInvalid = -1, wantValid = -1;
        if (spec.invalidShare().isPresent()) {
            wantInvalid = (int) Math.round(spec.invalidShare().getAsDouble() * size);
            wantValid = size - wantInvalid;
        }
        Joint.Corrector corrector = joint.newCorrector();
        PatternSet.Builder out = new PatternSet.Builder(size);
        double[] q = new double[4], k = new double[4], target = new double[4];
        int haveValid = 0, haveInvalid = 0, excluded = 0;
        long draws = 0, maxDraws = MAX_DRAWS_PER_PATTERN * size + 1_000_000;
        while (out.size() < size) {
            if (++draws > maxDraws) {
                throw new BalancingException(String.format(
                        "cannot balance the %s split to an invalid share of %s: after %d draws it has %d of %d"
                                + " valid and %d of %d invalid patterns", split.label(),
                        spec.invalidShare().getAsDouble(), draws - 1, haveValid, wantValid, haveInvalid,
                        wantInvalid));
            }
            spec.sampler().sample(rng, joint.limb().restDirection(), q);
            boolean valid = corrector.correction(q, 0, k, 0);
            if (!valid && !corrector.lastUnique()) {
                excluded++;
                continue;
            }
            if (wantValid >= 0 && (valid ? haveValid >= wantValid : haveInvalid >= wantInvalid)) {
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
            if (spec.target() == TargetKind.CORRECTION) {
                System.arraycopy(k, 0, target, 0, 4); // k depends on the rotation only, not on q's sign
            } else {
                // <k q, q> = k.w >= 0: the product is already on the input's side of the hypersphere
                QuaternionArrays.multiply(k, 0, q, 0, target, 0);
            }
            out.add(q, target, valid);
            if (valid) {
                haveValid++;
            } else {
                haveInvalid++;
            }
        }
        excludedOut[0] = excluded;
        return out.build();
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
