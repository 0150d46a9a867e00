package org.evojoint.dataset;

import java.util.OptionalDouble;

/**
 * What to generate: the sampler, split sizes, input hemisphere, target representation, optional balancing of
 * the invalid share, and the seed.
 *
 * @param invalidShare when present, each split has exactly {@code round(share * size)} invalid patterns
 *                     (rejection sampling); when empty, the share is whatever the sampler gives
 * @param inputMode    what the networks trained on this dataset are fed ({@link InputMode}); the generated
 *                     patterns are the same either way
 */
public record DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                          TargetKind target, OptionalDouble invalidShare, long seed, InputMode inputMode) {

    /** With the default input mode, {@link InputMode#SWING}. */
    public DatasetSpec(SamplerSpec sampler, int train, int validation, int test, HemisphereMode hemisphere,
                       TargetKind target, OptionalDouble invalidShare, long seed) {
        this(sampler, train, validation, test, hemisphere, target, invalidShare, seed, InputMode.SWING);
    }

    public DatasetSpec {
        java.util.Objects.requireNonNull(inputMode, "inputMode");
        if (train < 0 || validation < 0 || test < 0) {
            throw new IllegalArgumentException("split sizes must be non-negative");
        }
        if (invalidShare.isPresent() && !(invalidShare.getAsDouble() >= 0 && invalidShare.getAsDouble() <= 1)) {
            throw new IllegalArgumentException("the invalid share must be in [0, 1], got " + invalidShare);
        }
    }

    public int size(Split split) {
        switch (split) {
            case TRAIN: return train;
            case VALIDATION: return validation;
            default: return test;
        }
    }
}
